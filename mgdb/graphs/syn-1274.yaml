id: syn-1274
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18667779883600025, volume: 0.0988007875425094, height: 0.8734643734643733}
- {id: 1, label: BODY, length: 0.07795175179559209, volume: 0.152317880794702, height: 0.6765765765765764}
- {id: 2, label: LEG_B, length: 0.25280877012206115, volume: 0.2744764632181851, height: 0.2846463484761356}
- {id: 3, label: HEAD, length: 0.08703000732898249, volume: 0.12341149096115984, height: 0.897804054054054}
- {id: 4, label: UNLABELED, length: 0.010800632398780702, volume: 0.004027206013960981,
  height: 0.581081081081081}
- {id: 5, label: ARM_A, length: 0.1871241740261657, volume: 0.16627886164310005, height: 0.7323452484742808}
- {id: 6, label: LEG_A, length: 0.19760686549241754, volume: 0.18068730982638267,
  height: 0.4440690690690692}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
