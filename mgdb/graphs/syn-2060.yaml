id: syn-2060
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+lunge_l+hands_on_head+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: lunge_l
  left_arm_pose: hands_on_head
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.19267505456767273, volume: 0.16422840962718263,
  height: 0.677621283255086}
- {id: 1, label: LEG_B, length: 0.21954116643554222, volume: 0.18924020764511562,
  height: 0.23028770916094862}
- {id: 2, label: LOWBODY, length: 0.020429701176656732, volume: 0.029919773478055686,
  height: 0.4882629107981221}
- {id: 3, label: BODY, length: 0.0801176613465472, volume: 0.16951392166116092, height: 0.6135563380281689}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.26204281803853785, volume: 0.22387918829636622,
  height: 0.8776408450704226}
- {id: 5, label: LEG_A, length: 0.22519359843504325, volume: 0.22321849929211893,
  height: 0.2655935613682093}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
