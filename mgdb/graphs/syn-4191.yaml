id: syn-4191
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_A, length: 0.16740057120329271, volume: 0.10854023137917586,
  height: 0.6657452907452908}
- {id: 1, label: HEAD, length: 0.08155164336296941, volume: 0.10555050045495905, height: 0.9109555984555983}
- {id: 2, label: BODY, length: 0.10519162893447397, volume: 0.24762771350578444, height: 0.6829954954954954}
- {id: 3, label: ARM_B, length: 0.1880807532369805, volume: 0.09190172884440401, height: 0.7498793436293436}
- {id: 4, label: LEG_A, length: 0.23083088617081754, volume: 0.22240998310152085,
  height: 0.28378378378378377}
- {id: 5, label: LEG_B, length: 0.22694451709146587, volume: 0.2239698427141557, height: 0.4321028345418589}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
