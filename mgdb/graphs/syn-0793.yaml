id: syn-0793
topology: ARM*2+HEAD_UPARM+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LOWARM_B, length: 0.12271388234961869, volume: 0.029674206266860344,
  height: 0.491617933723197}
- {id: 1, label: ARM_B, length: 0.07332462600679986, volume: 0.06598879435567544,
  height: 0.6830409356725148}
- {id: 2, label: LOWARM_A, length: 0.07590491731437196, volume: 0.03538078439510271,
  height: 0.6339181286549709}
- {id: 3, label: LEG_B, length: 0.15875225572485652, volume: 0.07958082589748909,
  height: 0.17032163742690062}
- {id: 4, label: LEG_A, length: 0.10702733925384067, volume: 0.18458186345714875,
  height: 0.4198830409356725}
- {id: 5, label: UNLABELED, length: 0.017519431862784426, volume: 0.007055405685826935,
  height: 0.7192982456140351}
- {id: 6, label: ARM_A, length: 0.09275082725413027, volume: 0.17700767794148162,
  height: 0.6052631578947368}
- {id: 7, label: HEAD_UPARM, length: 0.10144008015663722, volume: 0.17856401743100228,
  height: 0.868421052631579}
- {id: 8, label: LEG_A, length: 0.2505666400769605, volume: 0.24216642456941273, height: 0.2529239766081872}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
