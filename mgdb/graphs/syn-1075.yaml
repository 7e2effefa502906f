id: syn-1075
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+squat+a_pose+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: squat
  left_arm_pose: a_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1683836715425125, volume: 0.13327935222672063, height: 0.5667641325536061}
- {id: 1, label: LEG_B, length: 0.16010190413768696, volume: 0.08267206477732793,
  height: 0.1630409356725146}
- {id: 2, label: BODY_LEGS, length: 0.08843969970186631, volume: 0.18712550607287448,
  height: 0.42056530214424953}
- {id: 3, label: BODY, length: 0.052970213150883044, volume: 0.09676113360323885,
  height: 0.5883040935672514}
- {id: 4, label: HEAD_UPARM, length: 0.10728255163516998, volume: 0.15149797570850201,
  height: 0.8499025341130605}
- {id: 5, label: LEG_A, length: 0.23988646794076435, volume: 0.2468825910931174, height: 0.23992852501624437}
- {id: 6, label: ARM_A, length: 0.18293549189111685, volume: 0.10178137651821863,
  height: 0.674089068825911}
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
