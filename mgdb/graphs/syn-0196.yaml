id: syn-0196
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.12507075905517012, volume: 0.09989421187849479,
  height: 0.7046783625730991}
- {id: 1, label: LEG_B, length: 0.274746816255747, volume: 0.22427081759105336, height: 0.2643405600722674}
- {id: 2, label: BODY, length: 0.08584321619339128, volume: 0.1565664198277165, height: 0.6461640211640213}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.10587900180564994, volume: 0.19253438113948917,
  height: 0.8811728395061728}
- {id: 4, label: LEG_A, length: 0.2877293655462966, volume: 0.23454737796584554, height: 0.2534979423868312}
- {id: 5, label: ARM_A, length: 0.12073084114374512, volume: 0.09218679159740063,
  height: 0.7046783625730991}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
