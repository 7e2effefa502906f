id: syn-2860
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1793039032542851, volume: 0.10259202788063602, height: 0.787878787878788}
- {id: 1, label: HEAD, length: 0.07648839229140955, volume: 0.11108690917011543, height: 0.7787134502923978}
- {id: 2, label: LOWBODY, length: 0.08157526420179288, volume: 0.1896101067305598,
  height: 0.5890608875128999}
- {id: 3, label: BODY, length: 0.013523221008020246, volume: 0.010346329775648007,
  height: 0.6865497076023391}
- {id: 4, label: LEG_B, length: 0.2555193278635002, volume: 0.2515791766499674, height: 0.22840755735492577}
- {id: 5, label: ARM_A, length: 0.16493629604202525, volume: 0.08603790023959922,
  height: 0.8525105868118573}
- {id: 6, label: LEG_A, length: 0.22865359533896684, volume: 0.24874754955347422,
  height: 0.3974415204678362}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
