id: syn-0293
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.20357064985718362, volume: 0.15083798882681565,
  height: 0.6855769230769231}
- {id: 1, label: LEG_B, length: 0.2285040993435078, volume: 0.19490999379267535, height: 0.23461538461538461}
- {id: 2, label: LOWBODY, length: 0.022680298459003195, volume: 0.02777777777777778,
  height: 0.49743589743589745}
- {id: 3, label: BODY, length: 0.08259654897187899, volume: 0.1845127250155183, height: 0.631111111111111}
- {id: 4, label: HEAD, length: 0.08548972404396532, volume: 0.11530105524518933, height: 0.8836538461538461}
- {id: 5, label: LEG_A, length: 0.23243486558950854, volume: 0.23215394165114833,
  height: 0.24666666666666665}
- {id: 6, label: ARM_A, length: 0.14472381373495255, volume: 0.09450651769087523,
  height: 0.6755244755244755}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
