id: syn-3835
topology: ARM+BODY+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2640
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2640
nodes:
- {id: 0, label: LOWARM_A, length: 0.07150745777034703, volume: 0.07485822306238187,
  height: 0.6025641025641025}
- {id: 1, label: LEG_B, length: 0.2975061495921003, volume: 0.20730938878386893, height: 0.2951566951566952}
- {id: 2, label: BODY, length: 0.0575001751776136, volume: 0.07548834278512918, height: 0.6524216524216523}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.14820586736905508, volume: 0.31884057971014496,
  height: 0.8525641025641024}
- {id: 4, label: LEG_A, length: 0.31672530568656804, volume: 0.24247006931316953,
  height: 0.30074786324786323}
- {id: 5, label: ARM_A, length: 0.10855504440431603, volume: 0.08103339634530561,
  height: 0.6522435897435898}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
