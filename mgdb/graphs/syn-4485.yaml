id: syn-4485
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.03586665348963724, volume: 0.0015461260951726509,
  height: 0.604225352112676}
- {id: 1, label: UNLABELED, length: 0.037981658505717664, volume: 0.000687167153410067,
  height: 0.5690140845070422}
- {id: 2, label: UNLABELED, length: 0.022862714495139942, volume: 0.0015461260951726509,
  height: 0.6032863849765258}
- {id: 3, label: ARM_A, length: 0.14876680733975806, volume: 0.097405943995877, height: 0.7354460093896714}
- {id: 4, label: HEAD_UPARM, length: 0.09697789855318167, volume: 0.1805531695584951,
  height: 0.9329309188464119}
- {id: 5, label: BODY_LEGS, length: 0.1831693519569042, volume: 0.4263013227967703,
  height: 0.6551101480678945}
- {id: 6, label: LEG_B, length: 0.2308198470332406, volume: 0.14662429135887303, height: 0.24144869215291753}
- {id: 7, label: LEG_A, length: 0.24355506862642054, volume: 0.1453358529462292, height: 0.22164566345441072}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
- [5, 7]
- [6, 7]
