id: syn-2497
topology: ARM+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_B, length: 0.12289216449827271, volume: 0.08281715989905943,
  height: 0.6147875816993464}
- {id: 1, label: LOWARM_A, length: 0.08356298996234793, volume: 0.042364456679666596,
  height: 0.7160633484162896}
- {id: 2, label: ARM_A, length: 0.08332358958114362, volume: 0.061481991282404225,
  height: 0.7867647058823529}
- {id: 3, label: LOWARM_B, length: 0.020346493554247457, volume: 0.011164640207998776,
  height: 0.752450980392157}
- {id: 4, label: LEG_B, length: 0.24670778361103426, volume: 0.22306339374474268,
  height: 0.27881558028616843}
- {id: 5, label: LOWARM_A, length: 0.08015649680578038, volume: 0.13695801789401238,
  height: 0.6388305322128851}
- {id: 6, label: HEAD_UPARM, length: 0.10538353287633878, volume: 0.2053987917718131,
  height: 0.8747276688453159}
- {id: 7, label: LEG_A, length: 0.2576269491108348, volume: 0.23675154852030283, height: 0.2605810616929698}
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
