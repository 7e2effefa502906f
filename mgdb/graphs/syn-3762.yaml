id: syn-3762
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.1414825049249895, volume: 0.09341173326206066, height: 0.7202083333333332}
- {id: 1, label: LEG_B, length: 0.2558196360423048, volume: 0.25243886141921684, height: 0.2767857142857142}
- {id: 2, label: HEAD, length: 0.09365198013640666, volume: 0.12628624883068287, height: 0.8976934523809524}
- {id: 3, label: BODY, length: 0.018992163125630387, volume: 0.014699986636375784,
  height: 0.767361111111111}
- {id: 4, label: LOWBODY, length: 0.07093960421673563, volume: 0.16490712281170652,
  height: 0.671875}
- {id: 5, label: LEG_A, length: 0.2677172865278271, volume: 0.24161432580515835, height: 0.26962209302325574}
- {id: 6, label: ARM_A, length: 0.15139682502610596, volume: 0.10664172123479887,
  height: 0.7281249999999999}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
