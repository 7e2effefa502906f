id: syn-1655
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.1773555394452338, volume: 0.09558347364331046, height: 0.8003565062388591}
- {id: 1, label: LEG_B, length: 0.21429321028356438, volume: 0.2563139489703406, height: 0.21705426356589144}
- {id: 2, label: LOWBODY, length: 0.05699387117512421, volume: 0.04118637482191426,
  height: 0.48021885521885516}
- {id: 3, label: LOWBODY, length: 0.013657230205452134, volume: 0.012304105685791997,
  height: 0.441077441077441}
- {id: 4, label: BODY, length: 0.06352986686938213, volume: 0.14739023442559254, height: 0.5685425685425685}
- {id: 5, label: HEAD_UPARM, length: 0.25684728492580433, volume: 0.2037300867763243,
  height: 0.8133462282398449}
- {id: 6, label: LEG_A, length: 0.217322997095439, volume: 0.2434917756767258, height: 0.21705426356589144}
edges:
- [0, 4]
- [0, 5]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
