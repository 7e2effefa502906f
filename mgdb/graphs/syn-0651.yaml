id: syn-0651
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.21030386567374051, volume: 0.1712829603368048, height: 0.6856617647058821}
- {id: 1, label: LEG_B, length: 0.21980543348023235, volume: 0.2099490361178817, height: 0.25084459459459457}
- {id: 2, label: BODY, length: 0.06986631953063129, volume: 0.1594283181918901, height: 0.6328124999999999}
- {id: 3, label: HEAD, length: 0.08760044275030777, volume: 0.1206514513627299, height: 0.8818359374999999}
- {id: 4, label: ARM_A, length: 0.1873781683577152, volume: 0.10403279415023267, height: 0.6910282258064516}
- {id: 5, label: LEG_A, length: 0.22504577020737296, volume: 0.23465543984046092,
  height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
