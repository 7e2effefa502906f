id: syn-3991
topology: ARM+BODY+BODY_LEGS+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4500
nodes:
- {id: 0, label: LOWARM_A, length: 0.11925004171083083, volume: 0.09765770231751147,
  height: 0.6671223513328777}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.11235797025184927, volume: 0.20361878795389765,
  height: 0.8961038961038961}
- {id: 2, label: BODY_LEGS, length: 0.13742085052734915, volume: 0.3032593877803941,
  height: 0.5517512790240061}
- {id: 3, label: BODY, length: 0.048296023659664226, volume: 0.057256165571942, height: 0.7402597402597402}
- {id: 4, label: ARM_A, length: 0.15067857763806122, volume: 0.10881150080555212,
  height: 0.6961038961038961}
- {id: 5, label: LEG_B, length: 0.20260153640171155, volume: 0.12442681868880902,
  height: 0.2271284271284271}
- {id: 6, label: LEG_A, length: 0.22939499981053377, volume: 0.10496963688189366,
  height: 0.17917267917267915}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
