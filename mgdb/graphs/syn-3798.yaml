id: syn-3798
topology: ARM*2+BODY+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1470
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1470
nodes:
- {id: 0, label: ARM_A, length: 0.13021600088406035, volume: 0.10980796494393606,
  height: 0.6722807017543859}
- {id: 1, label: LEG_A, length: 0.2784078965445321, volume: 0.23869055290630234, height: 0.25741496598639463}
- {id: 2, label: LOWBODY, length: 0.03359490923927226, volume: 0.06933883232375306,
  height: 0.6066666666666666}
- {id: 3, label: BODY, length: 0.05612373185948777, volume: 0.06676118056450574, height: 0.6933333333333332}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.12417942105654965, volume: 0.20891867508699571,
  height: 0.8733333333333334}
- {id: 5, label: LEG_B, length: 0.28381321632173323, volume: 0.23546848820724317,
  height: 0.26416666666666666}
- {id: 6, label: ARM_B, length: 0.09366482409436468, volume: 0.07101430596726381,
  height: 0.6276923076923078}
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
