id: syn-1142
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+lunge_l+walk_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: lunge_l
  left_arm_pose: walk_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.10118791936655783, volume: 0.07806979750107712,
  height: 0.6260364842454395}
- {id: 1, label: LOWBODY, length: 0.06839404923964798, volume: 0.03705299439896597,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.07093046918057032, volume: 0.05937096079276175,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.01663306723222168, volume: 0.012063765618267988,
  height: 0.7649253731343283}
- {id: 4, label: LEG_B, length: 0.22776511698685448, volume: 0.2101680310211116, height: 0.2608208955223881}
- {id: 5, label: LOWBODY, length: 0.069098211335095, volume: 0.13692373976734168,
  height: 0.6557213930348259}
- {id: 6, label: UNLABELED, length: 0.012621488194280472, volume: 0.0029297716501507976,
  height: 0.7761194029850746}
- {id: 7, label: HEAD, length: 0.06280870830736414, volume: 0.12399827660491168, height: 0.8955223880597014}
- {id: 8, label: ARM_A, length: 0.1542822966887068, volume: 0.1077983627746661, height: 0.6407960199004974}
- {id: 9, label: LEG_A, length: 0.21627867346870136, volume: 0.23162429987074537,
  height: 0.28139788860575166}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 9]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 9]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 8]
- [7, 8]
