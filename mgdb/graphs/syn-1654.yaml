id: syn-1654
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_r+hands_on_head+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_r
  left_arm_pose: hands_on_head
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.18883494456703181, volume: 0.0920178886027917, height: 0.8185654008438819}
- {id: 1, label: LEG_B, length: 0.20902099672933458, volume: 0.24759452500338797,
  height: 0.46279715961716583}
- {id: 2, label: BODY, length: 0.06967473516989167, volume: 0.18295161946063151, height: 0.6645569620253164}
- {id: 3, label: UNLABELED, length: 0.013849458005050412, volume: 0.005691828160997424,
  height: 0.7721518987341771}
- {id: 4, label: HEAD_UPARM, length: 0.26150926516406564, volume: 0.21317251660116543,
  height: 0.8893078373283059}
- {id: 5, label: LEG_A, length: 0.2571106003646261, volume: 0.25857162217102586, height: 0.2568875651526433}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
