id: syn-0581
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.18496446393073082, volume: 0.10623582766439908,
  height: 0.7616438356164383}
- {id: 1, label: BODY_ARM, length: 0.09386873412772907, volume: 0.1973922902494331,
  height: 0.684931506849315}
- {id: 2, label: HEAD_UPARM, length: 0.10851627057578646, volume: 0.18174603174603174,
  height: 0.8904109589041096}
- {id: 3, label: LEG_B, length: 0.3403767510905734, volume: 0.28356009070294785, height: 0.2762091137824993}
- {id: 4, label: LEG_A, length: 0.2722737802751803, volume: 0.2310657596371882, height: 0.45308219178082193}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
