id: syn-3232
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18539955571727182, volume: 0.10225773915742106,
  height: 0.7826215022091312}
- {id: 1, label: BODY, length: 0.07861607121902077, volume: 0.16874854527116145, height: 0.5876288659793814}
- {id: 2, label: UNLABELED, length: 0.01138253902059797, volume: 0.005043059973620917,
  height: 0.6804123711340206}
- {id: 3, label: HEAD, length: 0.07959253869274707, volume: 0.11862828768717512, height: 0.7680412371134021}
- {id: 4, label: ARM_A, length: 0.16859806599966512, volume: 0.10124912716269688,
  height: 0.8405283505154639}
- {id: 5, label: LEG_B, length: 0.25724897361267257, volume: 0.2657304678407945, height: 0.23444062619320344}
- {id: 6, label: LEG_A, length: 0.21916225573802467, volume: 0.23834277290713013,
  height: 0.40026893769610034}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
