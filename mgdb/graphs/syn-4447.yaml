id: syn-4447
topology: ARM*2+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: '13_32:30'
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 30
nodes:
- {id: 0, label: LEG_B, length: 0.18643840314840757, volume: 0.08262967430639323,
  height: 0.15229885057471262}
- {id: 1, label: ARM_B, length: 0.14768725085891007, volume: 0.1112183353437877, height: 0.6965909090909091}
- {id: 2, label: BODY_LEGS, length: 0.2180623307802993, volume: 0.44451145958986726,
  height: 0.5372474747474746}
- {id: 3, label: UNLABELED, length: 0.015459498784133486, volume: 0.005186972255729795,
  height: 0.7499999999999999}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.13101730018882185, volume: 0.19396863691194208,
  height: 0.8812499999999999}
- {id: 5, label: LEG_A, length: 0.18829549962777836, volume: 0.08299155609167672,
  height: 0.14368279569892473}
- {id: 6, label: ARM_A, length: 0.11303971661164935, volume: 0.07949336550060312,
  height: 0.6720588235294118}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
