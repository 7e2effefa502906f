id: syn-1249
topology: ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.1154510346194301, volume: 0.08161634103019538,
  height: 0.6281094527363184}
- {id: 1, label: LOWARM_A, length: 0.08459608774542782, volume: 0.044049733570159864,
  height: 0.7359357060849597}
- {id: 2, label: ARM_A, length: 0.08481397741412125, volume: 0.06074600355239788,
  height: 0.8006396588486141}
- {id: 3, label: UNLABELED, length: 0.01600235825865515, volume: 0.008614564831261102,
  height: 0.7723880597014926}
- {id: 4, label: LEG_B, length: 0.26808808228219244, volume: 0.22699822380106574,
  height: 0.26738259919912627}
- {id: 5, label: LOWARM_B, length: 0.07990000508178988, volume: 0.14476021314387214,
  height: 0.6562189054726366}
- {id: 6, label: HEAD_UPARMS_BODY, length: 0.09350240335089956, volume: 0.19982238010657194,
  height: 0.880597014925373}
- {id: 7, label: LEG_A, length: 0.2576460512474839, volume: 0.23339253996447606, height: 0.2876687988628286}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
