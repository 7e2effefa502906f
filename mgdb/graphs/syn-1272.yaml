id: syn-1272
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.17114084299951074, volume: 0.10447242726877985,
  height: 0.8274828767123287}
- {id: 1, label: BODY, length: 0.07465727032927691, volume: 0.15883630047763786, height: 0.6712328767123288}
- {id: 2, label: LEG_B, length: 0.2404565668722384, volume: 0.24290056448111158, height: 0.2567004169148302}
- {id: 3, label: HEAD, length: 0.08323569996543193, volume: 0.12748588797221017, height: 0.9024979854955679}
- {id: 4, label: ARM_A, length: 0.19633645474948186, volume: 0.16951801997394703,
  height: 0.7236099919419824}
- {id: 5, label: LEG_A, length: 0.23417316508406022, volume: 0.19678679982631347,
  height: 0.25022831050228306}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
