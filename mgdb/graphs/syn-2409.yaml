id: syn-2409
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+walk_r+knee_raised_r+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: walk_r
  left_arm_pose: knee_raised_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.17029150284716807, volume: 0.09560821008149711,
  height: 0.7368421052631579}
- {id: 1, label: BODY, length: 0.08924203142600265, volume: 0.19830968910353153, height: 0.6718266253869968}
- {id: 2, label: LEG_B, length: 0.24891114538073034, volume: 0.23505885904014487,
  height: 0.2673572228443448}
- {id: 3, label: HEAD, length: 0.08401846161872505, volume: 0.13115001509206156, height: 0.9004934210526315}
- {id: 4, label: ARM_A, length: 0.16084786792078573, volume: 0.10753093872623, height: 0.8212341197822138}
- {id: 5, label: LEG_A, length: 0.24668899080658824, volume: 0.23234228795653486,
  height: 0.28289473684210525}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
