id: syn-3660
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19515943874214087, volume: 0.11976301311891661,
  height: 0.5448717948717949}
- {id: 1, label: HEAD, length: 0.0846582785237781, volume: 0.1242972008947464, height: 0.7393790849673203}
- {id: 2, label: LOWBODY, length: 0.06706391834258374, volume: 0.16165890816758358,
  height: 0.5412037037037036}
- {id: 3, label: BODY, length: 0.017395130396984572, volume: 0.014751224230699474,
  height: 0.6319444444444445}
- {id: 4, label: LEG_B, length: 0.21439004531912548, volume: 0.23196904661145032,
  height: 0.2299382716049383}
- {id: 5, label: ARM_A, length: 0.18264098828409073, volume: 0.09739435342482317,
  height: 0.8280228758169934}
- {id: 6, label: LEG_A, length: 0.23869220039129652, volume: 0.25016625355178046,
  height: 0.2112608932461873}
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
