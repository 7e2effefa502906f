id: syn-4222
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 630
nodes:
- {id: 0, label: ARM_B, length: 0.16908653174490004, volume: 0.08243243243243244,
  height: 0.7211965811965814}
- {id: 1, label: LEG_B, length: 0.23019724993998206, volume: 0.24283783783783783,
  height: 0.2946341463414634}
- {id: 2, label: LOWBODY, length: 0.08320952911815499, volume: 0.21094594594594596,
  height: 0.6538562091503269}
- {id: 3, label: BODY, length: 0.01703494013316253, volume: 0.016891891891891893,
  height: 0.7866666666666666}
- {id: 4, label: HEAD, length: 0.07638935595826568, volume: 0.1072972972972973, height: 0.9060740740740739}
- {id: 5, label: LEG_A, length: 0.2573448090419143, volume: 0.24527027027027026, height: 0.27193798449612394}
- {id: 6, label: ARM_A, length: 0.16673758406362046, volume: 0.09432432432432433,
  height: 0.7746502057613168}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
