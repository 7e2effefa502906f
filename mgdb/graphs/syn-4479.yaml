id: syn-4479
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1815
nodes:
- {id: 0, label: ARM_A, length: 0.16471677906908205, volume: 0.10369415807560137,
  height: 0.7306094182825486}
- {id: 1, label: BODY_LEGS, length: 0.22073457737708493, volume: 0.4562714776632302,
  height: 0.5921052631578947}
- {id: 2, label: HEAD_UPARM, length: 0.1361456867056284, volume: 0.2251718213058419,
  height: 0.894736842105263}
- {id: 3, label: LEG_A, length: 0.25163317029445287, volume: 0.11005154639175257,
  height: 0.1916118421052632}
- {id: 4, label: LEG_B, length: 0.22676978655375157, volume: 0.10481099656357387,
  height: 0.19736842105263158}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
