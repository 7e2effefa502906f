id: syn-0643
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.17345742639425193, volume: 0.10199456029011786,
  height: 0.8440123729562529}
- {id: 1, label: LEG_B, length: 0.2768030117086953, volume: 0.26631912964641885, height: 0.27572136403380937}
- {id: 2, label: BODY, length: 0.08081392647045088, volume: 0.16613780598368086, height: 0.6858447488584474}
- {id: 3, label: LEG_A, length: 0.232654442548925, volume: 0.2437669990933817, height: 0.4537671232876712}
- {id: 4, label: HEAD, length: 0.08222576466993761, volume: 0.12069356300997279, height: 0.9031963470319636}
- {id: 5, label: ARM_A, length: 0.15404542820773937, volume: 0.10108794197642791,
  height: 0.7608447488584473}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
