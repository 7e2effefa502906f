id: syn-3659
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+lunge_l+lunge_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: lunge_l
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.04736997927452086, volume: 0.0409899922095044,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.16209035769196625, volume: 0.13507520824593994,
  height: 0.6864814814814814}
- {id: 2, label: BODY, length: 0.017998872950751726, volume: 0.01216515850662192,
  height: 0.7566666666666665}
- {id: 3, label: LEG_B, length: 0.21896052228388208, volume: 0.21310001797806674,
  height: 0.2621739130434782}
- {id: 4, label: LOWBODY, length: 0.06468996927751161, volume: 0.12752442020734703,
  height: 0.63375}
- {id: 5, label: HEAD, length: 0.08805453663762591, volume: 0.1233894648528795, height: 0.8792982456140349}
- {id: 6, label: LEG_A, length: 0.20998341645150845, volume: 0.24150536345658294,
  height: 0.27652777777777776}
- {id: 7, label: ARM_A, length: 0.15845006119664862, volume: 0.1048121292023731, height: 0.8563809523809524}
- {id: 8, label: UNLABELED, length: 0.011905082177919862, volume: 0.0005393420027566369,
  height: 0.9066666666666666}
- {id: 9, label: UNLABELED, length: 0.02049720205766458, volume: 0.0008989033379277281,
  height: 0.8879999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
