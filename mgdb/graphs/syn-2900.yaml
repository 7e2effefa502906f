id: syn-2900
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.1924273516737932, volume: 0.10134575569358178, height: 0.7987891737891739}
- {id: 1, label: LEG_B, length: 0.23275310240081684, volume: 0.2645962732919255, height: 0.21829710144927536}
- {id: 2, label: BODY, length: 0.06363109543904623, volume: 0.16407867494824016, height: 0.5287037037037038}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.26960670179574725, volume: 0.21853002070393376,
  height: 0.7973856209150328}
- {id: 4, label: LEG_A, length: 0.2415817486905965, volume: 0.25144927536231887, height: 0.21799516908212557}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
