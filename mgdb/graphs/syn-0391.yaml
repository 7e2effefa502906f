id: syn-0391
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.24989403087652318, volume: 0.23368066196751455,
  height: 0.4660997732426304}
- {id: 1, label: ARM_A, length: 0.17636268282092343, volume: 0.1028194912657064, height: 0.880030721966206}
- {id: 2, label: BODY, length: 0.07753651424441062, volume: 0.19353355807539074, height: 0.7142857142857143}
- {id: 3, label: LEG_A, length: 0.2752634844912254, volume: 0.2542139135764634, height: 0.28053830227743254}
- {id: 4, label: HEAD_UPARM, length: 0.22094328756691733, volume: 0.2157523751149249,
  height: 0.957400257400257}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
