id: syn-1140
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.08887978670436779, volume: 0.09048530758345126,
  height: 0.6303258145363407}
- {id: 1, label: LEG_B, length: 0.25712810692239213, volume: 0.25896944976275704,
  height: 0.24090318388564003}
- {id: 2, label: LOWBODY, length: 0.0608828565004598, volume: 0.09614584200449514,
  height: 0.5865497076023392}
- {id: 3, label: BODY, length: 0.020075644433424786, volume: 0.016232414883875803,
  height: 0.6842105263157895}
- {id: 4, label: HEAD_UPARM, length: 0.11803802172143442, volume: 0.17006576209106805,
  height: 0.8508771929824562}
- {id: 5, label: LEG_A, length: 0.25880922436893733, volume: 0.26879214184633315,
  height: 0.24577208787735108}
- {id: 6, label: ARM_A, length: 0.19618635934898362, volume: 0.09930908182801966,
  height: 0.6058897243107768}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
