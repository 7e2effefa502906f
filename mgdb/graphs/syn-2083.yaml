id: syn-2083
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_A, length: 0.19325309114302675, volume: 0.12414772727272728,
  height: 0.8014814814814816}
- {id: 1, label: LEG_B, length: 0.2412310404943399, volume: 0.23333333333333334, height: 0.46575757575757576}
- {id: 2, label: BODY, length: 0.08170124476679744, volume: 0.17452651515151515, height: 0.7005555555555555}
- {id: 3, label: HEAD_UPARM, length: 0.21229314938238342, volume: 0.2194128787878788,
  height: 0.9475783475783478}
- {id: 4, label: LEG_A, length: 0.2715214742134526, volume: 0.24857954545454547, height: 0.2708496732026144}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
