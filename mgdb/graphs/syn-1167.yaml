id: syn-1167
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_l+knee_raised_r+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16514274855391553, volume: 0.10359351196343758,
  height: 0.7781168265039233}
- {id: 1, label: BODY, length: 0.08068758947127501, volume: 0.04892911551214266, height: 0.6906370656370657}
- {id: 2, label: LOWBODY, length: 0.059507732106731236, volume: 0.09920243749439914,
  height: 0.6626819126819128}
- {id: 3, label: UNLABELED, length: 0.015040009184478854, volume: 0.006272963527197777,
  height: 0.768018018018018}
- {id: 4, label: LEG_B, length: 0.23649904169313546, volume: 0.27825073931355854,
  height: 0.2846463484761356}
- {id: 5, label: HEAD, length: 0.08389445566152827, volume: 0.13558562595214624, height: 0.891891891891892}
- {id: 6, label: ARM_A, length: 0.16732988654324532, volume: 0.10664037996236223,
  height: 0.8135557432432433}
- {id: 7, label: LEG_A, length: 0.19189853678569027, volume: 0.22152522627475577,
  height: 0.4512802275960172}
edges:
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 7]
