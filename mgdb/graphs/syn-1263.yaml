id: syn-1263
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.0976331529600821, volume: 0.07904046941064803,
  height: 0.6099033816425121}
- {id: 1, label: LOWBODY, length: 0.06757650937026474, volume: 0.03710415048753128,
  height: 0.714975845410628}
- {id: 2, label: ARM_A, length: 0.07008261052687388, volume: 0.05962550694624212,
  height: 0.7774327122153211}
- {id: 3, label: BODY, length: 0.020982603665053366, volume: 0.011821554922771593,
  height: 0.746376811594203}
- {id: 4, label: LEG_B, length: 0.22671329737765128, volume: 0.2201225299853309, height: 0.2596323789324849}
- {id: 5, label: LOWBODY, length: 0.06831055594913497, volume: 0.13245318836828027,
  height: 0.6381642512077295}
- {id: 6, label: HEAD_UPARM, length: 0.23081845590049668, volume: 0.23125377513159032,
  height: 0.8911433172302738}
- {id: 7, label: LEG_A, length: 0.21788281425044295, volume: 0.22857882474760546,
  height: 0.27933057280883355}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
