id: syn-3249
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.032285897862431655, volume: 0.0025281544472535045,
  height: 0.9197530864197532}
- {id: 1, label: ARM_A, length: 0.18349901493993626, volume: 0.09775530529380219,
  height: 0.8708349926987922}
- {id: 2, label: UNLABELED, length: 0.022786005791879657, volume: 0.001072550371562093,
  height: 0.9135802469135803}
- {id: 3, label: LEG_B, length: 0.2861621208615235, volume: 0.2498276258331418, height: 0.26699588477366254}
- {id: 4, label: BODY_ARM, length: 0.09893043444350264, volume: 0.24170688730560025,
  height: 0.6728395061728395}
- {id: 5, label: HEAD_UPARM, length: 0.09702545743385878, volume: 0.17229755611736766,
  height: 0.8948331047096479}
- {id: 6, label: LEG_A, length: 0.2793110686668675, volume: 0.2348119206312725, height: 0.27195517030032396}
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
