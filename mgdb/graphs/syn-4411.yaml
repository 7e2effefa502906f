id: syn-4411
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1950
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1950
nodes:
- {id: 0, label: BODY_LEGS, length: 0.12338773582180697, volume: 0.33260841755149034,
  height: 0.6121376811594201}
- {id: 1, label: ARM_B, length: 0.1737762573292029, volume: 0.07918638864014328, height: 0.8949404761904762}
- {id: 2, label: LEG_B, length: 0.21812936970373198, volume: 0.1587565562236152, height: 0.21473577235772356}
- {id: 3, label: LEG_A, length: 0.22974715275666088, volume: 0.16924651400793142,
  height: 0.21565040650406503}
- {id: 4, label: BODY, length: 0.036189176509497364, volume: 0.05679928361263912,
  height: 0.7826388888888889}
- {id: 5, label: HEAD, length: 0.06915988603339028, volume: 0.12152999872073686, height: 0.8934027777777777}
- {id: 6, label: ARM_A, length: 0.14961042184570966, volume: 0.08187284124344378,
  height: 0.7899038461538461}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
- [4, 6]
