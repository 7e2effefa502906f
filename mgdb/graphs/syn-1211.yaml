id: syn-1211
topology: ARM*2+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: ARM_B, length: 0.11374561559161342, volume: 0.22644960673129685,
  height: 0.5941176470588235}
- {id: 1, label: HEAD_UPARM, length: 0.11032645638319484, volume: 0.15995975855130784,
  height: 0.7705882352941177}
- {id: 2, label: LEG_B, length: 0.2573283379530204, volume: 0.214377172123651, height: 0.389825119236884}
- {id: 3, label: ARM_A, length: 0.20618683046091435, volume: 0.11267605633802816,
  height: 0.8356997971602435}
- {id: 4, label: LEG_A, length: 0.31241275961125714, volume: 0.28653740625571605,
  height: 0.2478097622027534}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
