id: syn-2328
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.026564740400400175, volume: 0.001437542558825755,
  height: 0.9588744588744588}
- {id: 1, label: ARM_B, length: 0.16565899872747766, volume: 0.1045623061209049, height: 0.8926127635805056}
- {id: 2, label: UNLABELED, length: 0.020838295384844826, volume: 0.000832261481425437,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.2323599495012026, volume: 0.24559279715517895, height: 0.2683982683982684}
- {id: 4, label: LOWBODY, length: 0.06287650953618255, volume: 0.17401830975259136,
  height: 0.6629148629148629}
- {id: 5, label: BODY, length: 0.014648694184847755, volume: 0.017704471513959298,
  height: 0.7777777777777777}
- {id: 6, label: HEAD, length: 0.08354142219631441, volume: 0.12635242490731635, height: 0.9018759018759018}
- {id: 7, label: LEG_A, length: 0.2323599495012026, volume: 0.2348490580313233, height: 0.2683982683982684}
- {id: 8, label: ARM_A, length: 0.16115144056752723, volume: 0.0946508284784747, height: 0.7350649350649351}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
