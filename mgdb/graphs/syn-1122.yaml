id: syn-1122
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r+arm_raised_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_raised_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02740375903729679, volume: 0.000715499508094088,
  height: 0.9195402298850573}
- {id: 1, label: ARM_B, length: 0.1899473070467332, volume: 0.10911367498434843, height: 0.7750169033130494}
- {id: 2, label: LEG_B, length: 0.20287324325390532, volume: 0.22368303371791431,
  height: 0.383847549909256}
- {id: 3, label: BODY, length: 0.07641182496818057, volume: 0.16367051247652264, height: 0.5758620689655174}
- {id: 4, label: LEG_A, length: 0.24609544107894415, volume: 0.2755567480547357, height: 0.24211298606016135}
- {id: 5, label: HEAD, length: 0.08029841760156213, volume: 0.12279760307664787, height: 0.7689655172413792}
- {id: 6, label: ARM_A, length: 0.17697000701337778, volume: 0.10446292818173686,
  height: 0.8388822829964327}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
