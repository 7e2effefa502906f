id: syn-0665
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1738957831024374, volume: 0.10365029292474087, height: 0.6213450292397661}
- {id: 1, label: BODY, length: 0.08289661240259383, volume: 0.19197836863452003, height: 0.5271929824561403}
- {id: 2, label: HEAD, length: 0.09211754258551128, volume: 0.12156376746282108, height: 0.7425986842105262}
- {id: 3, label: LEG_B, length: 0.23545286730937295, volume: 0.24740874267688148,
  height: 0.21675900277008306}
- {id: 4, label: ARM_A, length: 0.17826189248357927, volume: 0.10432627309598919,
  height: 0.8157894736842105}
- {id: 5, label: LEG_A, length: 0.23737530211650543, volume: 0.2310725552050473, height: 0.21662387676508338}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
