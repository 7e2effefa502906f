id: syn-3725
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l+hands_on_hips+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_hips
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.20498002264634693, volume: 0.11438147471054237,
  height: 0.827099827099827}
- {id: 1, label: LEG_A, length: 0.2503249797633431, volume: 0.2656916514320537, height: 0.22850297850297846}
- {id: 2, label: LOWBODY, length: 0.06217778304917839, volume: 0.14156002437538087,
  height: 0.5656565656565656}
- {id: 3, label: BODY, length: 0.015806323401215645, volume: 0.017062766605728214,
  height: 0.6565656565656566}
- {id: 4, label: HEAD, length: 0.0825255449830578, volume: 0.12053625837903717, height: 0.7571796395325807}
- {id: 5, label: LEG_A, length: 0.019053878754523246, volume: 0.021145642900670322,
  height: 0.48316498316498313}
- {id: 6, label: LEG_B, length: 0.19178798374120798, volume: 0.1780012187690433, height: 0.37853535353535345}
- {id: 7, label: ARM_A, length: 0.1733434836611268, volume: 0.14162096282754422, height: 0.6168981481481481}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
