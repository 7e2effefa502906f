id: syn-1629
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.023417152766914327, volume: 0.0009353287012292891,
  height: 0.9577922077922079}
- {id: 1, label: ARM_A, length: 0.20209326462116795, volume: 0.09086050240513095,
  height: 0.8926127635805052}
- {id: 2, label: UNLABELED, length: 0.025199431257197195, volume: 0.0013361838588989846,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.28044913363423757, volume: 0.23957776590058794,
  height: 0.2631857937980387}
- {id: 4, label: BODY_ARM, length: 0.10026074948449722, volume: 0.27044361304115444,
  height: 0.6822991822991823}
- {id: 5, label: HEAD_UPARM, length: 0.09219704202283603, volume: 0.16688936397648316,
  height: 0.9023268398268398}
- {id: 6, label: LEG_A, length: 0.27638322621314965, volume: 0.22995724211651525,
  height: 0.2631857937980387}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
