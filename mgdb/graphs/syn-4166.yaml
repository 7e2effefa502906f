id: syn-4166
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:810
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 810
nodes:
- {id: 0, label: LEG_A, length: 0.2280001520142138, volume: 0.17788079470198676, height: 0.29747000521648415}
- {id: 1, label: ARM_A, length: 0.18753904174699895, volume: 0.1047682119205298, height: 0.792488262910798}
- {id: 2, label: BODY, length: 0.12582918440206245, volume: 0.3262251655629139, height: 0.6692274861288945}
- {id: 3, label: HEAD, length: 0.06791675446750692, volume: 0.11006622516556291, height: 0.9213615023474179}
- {id: 4, label: LEG_B, length: 0.2151986660533678, volume: 0.18728476821192055, height: 0.2536480142113945}
- {id: 5, label: ARM_B, length: 0.17551620131584997, volume: 0.09377483443708609,
  height: 0.8076923076923077}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
