id: syn-2435
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l+squat+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
  left_arm_pose: squat
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18691841694500733, volume: 0.16133862394250204,
  height: 0.7166666666666667}
- {id: 1, label: BODY, length: 0.023677374796787692, volume: 0.022010930598188212,
  height: 0.75}
- {id: 2, label: HEAD, length: 0.08193545398459565, volume: 0.12652541738414314, height: 0.8906249999999999}
- {id: 3, label: LOWBODY, length: 0.052871242124406595, volume: 0.10863217788425543,
  height: 0.6484374999999999}
- {id: 4, label: UNLABELED, length: 0.014209495775654342, volume: 0.007187242644306355,
  height: 0.5625000000000001}
- {id: 5, label: LEG_B, length: 0.22888632947518142, volume: 0.21486860822040876,
  height: 0.29645270270270263}
- {id: 6, label: ARM_A, length: 0.17138777157577484, volume: 0.1149210151980235, height: 0.8374999999999999}
- {id: 7, label: LEG_A, length: 0.24011391532259221, volume: 0.24451598412817246,
  height: 0.28311011904761896}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
