id: syn-4632
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3885
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3885
nodes:
- {id: 0, label: BODY_LEGS, length: 0.2637694492606867, volume: 0.20402724311519102,
  height: 0.1135005973715651}
- {id: 1, label: BODY_LEGS, length: 0.20867817288478188, volume: 0.47764287829434415,
  height: 0.4517048065435162}
- {id: 2, label: ARM_B, length: 0.21481705606088766, volume: 0.09283387622149837,
  height: 0.8163771712158812}
- {id: 3, label: ARM_A, length: 0.22296936723082514, volume: 0.10904649096831509,
  height: 0.7894736842105264}
- {id: 4, label: HEAD, length: 0.08976595456281873, volume: 0.11644951140065148, height: 0.7573924731182796}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
