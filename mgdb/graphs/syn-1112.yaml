id: syn-1112
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.21314839304267635, volume: 0.0961504346283484, height: 0.8323063380281691}
- {id: 1, label: BODY, length: 0.10030476154118986, volume: 0.03512506652474721, height: 0.7586854460093897}
- {id: 2, label: BODY_LEGS, length: 0.3223585008464595, volume: 0.6288806102536809,
  height: 0.37374245472837014}
- {id: 3, label: HEAD, length: 0.1939974423387591, volume: 0.14688664183076103, height: 0.9286384976525822}
- {id: 4, label: ARM_A, length: 0.1701909022309152, volume: 0.0929572467624623, height: 0.8559046587215603}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
