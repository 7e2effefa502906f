id: syn-0962
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.019858295490363987, volume: 0.000800711743772242,
  height: 0.4885057471264368}
- {id: 1, label: UNLABELED, length: 0.019438631276835275, volume: 0.0009786476868327402,
  height: 0.4885057471264368}
- {id: 2, label: UNLABELED, length: 0.021242296471536793, volume: 0.0011565836298932386,
  height: 0.5114942528735632}
- {id: 3, label: UNLABELED, length: 0.011896532125932018, volume: 0.0011565836298932386,
  height: 0.5172413793103448}
- {id: 4, label: ARM_B, length: 0.1491623791478201, volume: 0.11005338078291815, height: 0.6416858237547893}
- {id: 5, label: LEG_B, length: 0.20284833623537565, volume: 0.22259786476868326,
  height: 0.383847549909256}
- {id: 6, label: LOWBODY, length: 0.07260740333878835, volume: 0.16414590747330962,
  height: 0.5752234993614305}
- {id: 7, label: LEG_A, length: 0.24351445983323958, volume: 0.27553380782918147,
  height: 0.24712643678160912}
- {id: 8, label: BODY, length: 0.01763209611262931, volume: 0.014412811387900357,
  height: 0.6781609195402298}
- {id: 9, label: HEAD, length: 0.07722126905141326, volume: 0.12072953736654804, height: 0.7753147235905855}
- {id: 10, label: ARM_A, length: 0.16457830091606554, volume: 0.08843416370106762,
  height: 0.8449644225506294}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
