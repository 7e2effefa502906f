id: syn-3865
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 720
nodes:
- {id: 0, label: BODY_LEGS, length: 0.39901245382023126, volume: 0.6750222674640539,
  height: 0.41921768707483}
- {id: 1, label: BODY, length: 0.02592495829949396, volume: 0.02150400814352971, height: 0.8373015873015872}
- {id: 2, label: ARM_A, length: 0.2682643064247079, volume: 0.10739279806591169, height: 0.7113997113997113}
- {id: 3, label: ARM_B, length: 0.20392991762280333, volume: 0.08792467235017178,
  height: 0.7401528512639622}
- {id: 4, label: HEAD, length: 0.10286836383276353, volume: 0.10815625397633287, height: 0.9195011337868481}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
