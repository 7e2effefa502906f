id: syn-3883
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1350
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1350
nodes:
- {id: 0, label: LEG_B, length: 0.23635085594929142, volume: 0.2386820251808197, height: 0.36801305589555283}
- {id: 1, label: LEG_A, length: 0.25315986668833623, volume: 0.24859362443075272,
  height: 0.3809523809523809}
- {id: 2, label: LOWBODY, length: 0.06949078456395437, volume: 0.1655504955799625,
  height: 0.7953216374269007}
- {id: 3, label: BODY, length: 0.028558787197703238, volume: 0.038173051165282613,
  height: 0.9020467836257309}
- {id: 4, label: ARM_A, length: 0.1719674039726109, volume: 0.10835788909724083, height: 0.7768780926675664}
- {id: 5, label: ARM_B, length: 0.16602474483356153, volume: 0.07406911331368872,
  height: 0.8241115609536661}
- {id: 6, label: HEAD, length: 0.07444755679454236, volume: 0.1265738012322529, height: 0.9791144527986634}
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
