id: syn-2530
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.19263751506971308, volume: 0.12269048709726676,
  height: 0.8340501792114694}
- {id: 1, label: LEG_B, length: 0.2624878239711625, volume: 0.25209955718430294, height: 0.23958333333333334}
- {id: 2, label: BODY, length: 0.08331190368689335, volume: 0.17460681020003055, height: 0.5888888888888889}
- {id: 3, label: HEAD_UPARM, length: 0.2290043612937933, volume: 0.2165979538860895,
  height: 0.794850948509485}
- {id: 4, label: LEG_A, length: 0.2325583959784378, volume: 0.2340051916323103, height: 0.40583333333333327}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
