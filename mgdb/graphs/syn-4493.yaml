id: syn-4493
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1455
nodes:
- {id: 0, label: UNLABELED, length: 0.04209154528276382, volume: 0.008601216333622938,
  height: 0.10763888888888891}
- {id: 1, label: LEG_A, length: 0.037401518298808265, volume: 0.014509122502172025,
  height: 0.043650793650793655}
- {id: 2, label: LEG_B, length: 0.11712855819402361, volume: 0.06985230234578628,
  height: 0.20833333333333337}
- {id: 3, label: LOWARM_A, length: 0.05927053185047735, volume: 0.06524761077324066,
  height: 0.6260288065843621}
- {id: 4, label: BODY_LEGS, length: 0.1120361570235686, volume: 0.24943527367506516,
  height: 0.46574074074074073}
- {id: 5, label: BODY_ARM, length: 0.10066379692933097, volume: 0.20191138140747178,
  height: 0.7080246913580246}
- {id: 6, label: LEG_A, length: 0.09664380868808388, volume: 0.03588184187662902,
  height: 0.04079861111111111}
- {id: 7, label: LEG_B, length: 0.09081579033413335, volume: 0.057862728062554304,
  height: 0.22916666666666669}
- {id: 8, label: LEG_A, length: 0.027569456802721326, volume: 0.012337098175499567,
  height: 0.03333333333333334}
- {id: 9, label: HEAD_UPARM, length: 0.09104976664777661, volume: 0.18384013900955692,
  height: 0.9027777777777778}
- {id: 10, label: ARM_A, length: 0.17935217909624784, volume: 0.09869678540399654,
  height: 0.7559523809523808}
- {id: 11, label: UNLABELED, length: 0.021388764562291482, volume: 0.00034752389226759344,
  height: 0.6458333333333333}
- {id: 12, label: UNLABELED, length: 0.024588126289772697, volume: 0.001476976542137272,
  height: 0.6305555555555555}
edges:
- [0, 1]
- [0, 2]
- [0, 6]
- [0, 7]
- [1, 2]
- [1, 6]
- [1, 8]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 9]
- [5, 10]
- [6, 7]
- [6, 8]
- [9, 10]
- [10, 11]
- [10, 12]
- [11, 12]
