id: syn-1551
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11101782297776151, volume: 0.09264443878849579,
  height: 0.6293260473588344}
- {id: 1, label: LEG_B, length: 0.25703284428378737, volume: 0.2630440315601934, height: 0.23446435379336636}
- {id: 2, label: BODY, length: 0.0756678283656418, volume: 0.15131076609824382, height: 0.5667447306791568}
- {id: 3, label: HEAD_UPARM, length: 0.10940738045110589, volume: 0.1575464494782387,
  height: 0.8515962036238136}
- {id: 4, label: LEG_A, length: 0.2643009674389649, volume: 0.24510053448714683, height: 0.23484559664506288}
- {id: 5, label: ARM_A, length: 0.18257315648273859, volume: 0.09035377958768133,
  height: 0.7826546800634585}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
