id: syn-0823
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09313577875160674, volume: 0.0987964989059081, height: 0.7243150684931507}
- {id: 1, label: LEG_B, length: 0.24843598159088226, volume: 0.23698030634573303,
  height: 0.40807498197548675}
- {id: 2, label: BODY, length: 0.07499542755508538, volume: 0.13544857768052515, height: 0.6712328767123289}
- {id: 3, label: HEAD_UPARM, length: 0.09645850800498879, volume: 0.15765864332603938,
  height: 0.8896051571313456}
- {id: 4, label: ARM_A, length: 0.21933400838944223, volume: 0.162363238512035, height: 0.7293482772934828}
- {id: 5, label: LEG_A, length: 0.2676402957079947, volume: 0.2087527352297593, height: 0.2567004169148302}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
