id: syn-3758
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 270
nodes:
- {id: 0, label: LEG_B, length: 0.2930105193930964, volume: 0.24119138149556402, height: 0.27991740730765774}
- {id: 1, label: HEAD_UPARM, length: 0.10580879596738783, volume: 0.1641318124207858,
  height: 0.8984859766691486}
- {id: 2, label: BODY_ARM, length: 0.12057909934762319, volume: 0.26628643852978456,
  height: 0.6835443037974683}
- {id: 3, label: LEG_A, length: 0.30953196170612524, volume: 0.24372623574144486,
  height: 0.2738220815752461}
- {id: 4, label: ARM_A, length: 0.17106962358576738, volume: 0.08466413181242079,
  height: 0.7026160337552743}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
