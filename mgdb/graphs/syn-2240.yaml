id: syn-2240
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19446063904018757, volume: 0.1090937067241114, height: 0.8648648648648647}
- {id: 1, label: LEG_B, length: 0.23320420656575747, volume: 0.25096168641329436,
  height: 0.28310502283105027}
- {id: 2, label: HEAD, length: 0.0815049103499543, volume: 0.13679027542698877, height: 0.896404109589041}
- {id: 3, label: BODY, length: 0.06355706412950732, volume: 0.15640867825819357, height: 0.6859852476290832}
- {id: 4, label: LEG_A, length: 0.2332042065657574, volume: 0.2401907985843976, height: 0.28310502283105027}
- {id: 5, label: ARM_A, length: 0.19406897334883594, volume: 0.1065548545930143, height: 0.8641243983709735}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
