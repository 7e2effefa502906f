id: syn-2219
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.20189495349622652, volume: 0.10699120412496207,
  height: 0.8294573643410853}
- {id: 1, label: LEG_B, length: 0.2400663218301838, volume: 0.2441613588110403, height: 0.3660944998154301}
- {id: 2, label: BODY, length: 0.07338267905319285, volume: 0.17318774643615406, height: 0.6049095607235142}
- {id: 3, label: HEAD, length: 0.08832130388269105, volume: 0.12882923870185015, height: 0.8074935400516796}
- {id: 4, label: ARM_A, length: 0.1667917035623429, volume: 0.10896269335759781, height: 0.6716118684843624}
- {id: 5, label: LEG_A, length: 0.22954303817536278, volume: 0.23786775856839548,
  height: 0.24501072076529765}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
