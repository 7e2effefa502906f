id: syn-3695
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWBODY, length: 0.05345803463929777, volume: 0.04141835518474374,
  height: 0.7253333333333333}
- {id: 1, label: ARM_B, length: 0.1843282437321436, volume: 0.13593563766388558, height: 0.6866666666666665}
- {id: 2, label: BODY, length: 0.0163158046730496, volume: 0.012395709177592373, height: 0.7566666666666665}
- {id: 3, label: LOWBODY, length: 0.020630112744889375, volume: 0.01692491060786651,
  height: 0.7199999999999999}
- {id: 4, label: LOWBODY, length: 0.05217185056740623, volume: 0.08629320619785459,
  height: 0.6188888888888889}
- {id: 5, label: HEAD_UPARM, length: 0.09845700893173423, volume: 0.17842669845053635,
  height: 0.8733333333333332}
- {id: 6, label: LEG_B, length: 0.2529164270322249, volume: 0.22634088200238378, height: 0.2675177304964539}
- {id: 7, label: LEG_A, length: 0.23131856562201755, volume: 0.22246722288438617,
  height: 0.2666666666666668}
- {id: 8, label: ARM_A, length: 0.09040395205723681, volume: 0.07979737783075089,
  height: 0.6768627450980392}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 8]
- [4, 6]
- [4, 7]
- [4, 8]
- [6, 7]
