id: syn-4081
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_A, length: 0.1464815908222958, volume: 0.11038641397981787, height: 0.6513157894736842}
- {id: 1, label: LEG_B, length: 0.2883280897768544, volume: 0.18742308638936747, height: 0.2665317139001349}
- {id: 2, label: BODY_ARM, length: 0.14082406941247116, volume: 0.2947329559438838,
  height: 0.6315789473684211}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.12948007877609644, volume: 0.20908195914349004,
  height: 0.8815789473684211}
- {id: 4, label: LEG_A, length: 0.2948861712122823, volume: 0.1983755845434408, height: 0.22796817625458993}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
