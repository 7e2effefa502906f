id: syn-0327
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19673336367675415, volume: 0.1002534051314539, height: 0.6928893178893181}
- {id: 1, label: HEAD, length: 0.07903183939489543, volume: 0.11118150142540385, height: 0.7734126984126986}
- {id: 2, label: BODY, length: 0.08176612337767405, volume: 0.19828951536268608, height: 0.5951058201058201}
- {id: 3, label: LEG_B, length: 0.22781256649639983, volume: 0.2382008235666772, height: 0.3881330309901739}
- {id: 4, label: ARM_A, length: 0.16090793782644497, volume: 0.08742477035159961,
  height: 0.8450176366843035}
- {id: 5, label: LEG_A, length: 0.2537481692278317, volume: 0.2646499841621792, height: 0.23378191856452712}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
