id: syn-3980
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4320
nodes:
- {id: 0, label: LEG_A, length: 0.27106132418315965, volume: 0.2171269988106251, height: 0.26231481481481483}
- {id: 1, label: LOWARM_A, length: 0.14282778815994224, volume: 0.10413638165719573,
  height: 0.5547089947089946}
- {id: 2, label: BODY_ARM, length: 0.10319967600862293, volume: 0.23126734505087881,
  height: 0.6928654970760234}
- {id: 3, label: LEG_B, length: 0.24612579865540618, volume: 0.2239989427778512, height: 0.29467700258397944}
- {id: 4, label: HEAD_UPARM, length: 0.08363488994798252, volume: 0.14153561517113783,
  height: 0.9066666666666666}
- {id: 5, label: ARM_A, length: 0.15315052304488647, volume: 0.08193471653231135,
  height: 0.7349333333333332}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
