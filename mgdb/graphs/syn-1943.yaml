id: syn-1943
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l+arm_raised_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1920761668169929, volume: 0.16649323621227888, height: 0.5798344894730436}
- {id: 1, label: LEG_B, length: 0.2174197250363429, volume: 0.18966985148046542, height: 0.19699310060755845}
- {id: 2, label: LOWBODY, length: 0.02023228756829752, volume: 0.029987702204143412,
  height: 0.4176706827309237}
- {id: 3, label: BODY, length: 0.08501695314485078, volume: 0.1815343865291836, height: 0.5252259036144579}
- {id: 4, label: HEAD, length: 0.07801112742963298, volume: 0.11361271402894711, height: 0.7398343373493975}
- {id: 5, label: LEG_A, length: 0.22301753719645534, volume: 0.22372528616024973,
  height: 0.2271944922547332}
- {id: 6, label: ARM_A, length: 0.18422620280742763, volume: 0.0949768233847318, height: 0.8141942771084337}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
