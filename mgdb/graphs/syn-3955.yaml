id: syn-3955
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3420
nodes:
- {id: 0, label: ARM_B, length: 0.10477179940517573, volume: 0.0883615248674577, height: 0.6701414743112436}
- {id: 1, label: LEG_B, length: 0.21800517469125558, volume: 0.1061600605907599, height: 0.15780590717299578}
- {id: 2, label: BODY_LEGS, length: 0.19295241049111067, volume: 0.4317091643524362,
  height: 0.5693480332108343}
- {id: 3, label: BODY, length: 0.026559130465384245, volume: 0.0325675334511487, height: 0.7848101265822784}
- {id: 4, label: HEAD, length: 0.09228870163400882, volume: 0.12951274930573087, height: 0.9050632911392404}
- {id: 5, label: ARM_A, length: 0.1655599067955456, volume: 0.10464529159303204, height: 0.7304852320675105}
- {id: 6, label: LEG_A, length: 0.19986287651751924, volume: 0.10704367583943447,
  height: 0.2079150298268587}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
