id: syn-3798
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1440
nodes:
- {id: 0, label: ARM_A, length: 0.13068883932020053, volume: 0.08318826162646109,
  height: 0.6772151898734178}
- {id: 1, label: UNLABELED, length: 0.01719773502606431, volume: 0.00820691370305894,
  height: 0.7834036568213782}
- {id: 2, label: HEAD_UPARM, length: 0.10786186261798271, volume: 0.17110171599104704,
  height: 0.8987341772151898}
- {id: 3, label: LEG_A, length: 0.20232375970684183, volume: 0.10134294951504602,
  height: 0.16195085629188383}
- {id: 4, label: BODY_LEGS, length: 0.18646218559414496, volume: 0.4140761004725193,
  height: 0.563554852320675}
- {id: 5, label: LEG_B, length: 0.19863634660740015, volume: 0.11788112409848298,
  height: 0.17386448250186154}
- {id: 6, label: ARM_B, length: 0.1568292711273654, volume: 0.10420293459338474, height: 0.6569436800587048}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
