id: syn-0367
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.17805322975611176, volume: 0.09747566909975669,
  height: 0.7955747955747954}
- {id: 1, label: LEG_B, length: 0.2251484493368766, volume: 0.25760340632603407, height: 0.2211779448621553}
- {id: 2, label: LOWBODY, length: 0.05718550959674827, volume: 0.052311435523114354,
  height: 0.46969696969696967}
- {id: 3, label: BODY, length: 0.05957266101360817, volume: 0.13199513381995134, height: 0.5402930402930403}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.2617057392239543, volume: 0.21608880778588807,
  height: 0.8019323671497585}
- {id: 5, label: LEG_A, length: 0.21833441107270105, volume: 0.24452554744525548,
  height: 0.2211779448621553}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
