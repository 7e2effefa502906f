id: syn-4033
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1260
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1260
nodes:
- {id: 0, label: LEG_B, length: 0.24796676999767855, volume: 0.20523382602374607,
  height: 0.3603515625}
- {id: 1, label: ARM_A, length: 0.18476542066174154, volume: 0.056094015023019146,
  height: 0.8949652777777778}
- {id: 2, label: LEG_A, length: 0.30068582872066796, volume: 0.2000242306760359, height: 0.2752403846153846}
- {id: 3, label: BODY_ARM, length: 0.2050091731224494, volume: 0.4500848073661255,
  height: 0.6722756410256411}
- {id: 4, label: HEAD, length: 0.06157280749746257, volume: 0.08856312091107342, height: 0.8987268518518515}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
