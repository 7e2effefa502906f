id: syn-4260
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 690
nodes:
- {id: 0, label: ARM_B, length: 0.16143295476747882, volume: 0.09039618856569709,
  height: 0.6405058905058905}
- {id: 1, label: HEAD, length: 0.08892093980159378, volume: 0.10769809428284856, height: 0.8980855855855856}
- {id: 2, label: BODY, length: 0.01767718575729466, volume: 0.014669007021063192,
  height: 0.7717717717717718}
- {id: 3, label: BODY_LEGS, length: 0.15363690329484447, volume: 0.3970661985957874,
  height: 0.5874913374913375}
- {id: 4, label: ARM_A, length: 0.16073455427870467, volume: 0.10857572718154464,
  height: 0.7088963963963963}
- {id: 5, label: LEG_B, length: 0.21268540999225297, volume: 0.14343029087261788,
  height: 0.1905541905541906}
- {id: 6, label: LEG_A, length: 0.20491205210783062, volume: 0.13816449348044132,
  height: 0.21374600406858468}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
