id: syn-3921
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2400
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2400
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16538698113167322, volume: 0.394677009495787,
  height: 0.6030779638085574}
- {id: 1, label: LEG_A, length: 0.2030056636642164, volume: 0.13227230172529086, height: 0.19412915851272022}
- {id: 2, label: ARM_A, length: 0.12476837867033516, volume: 0.07275645312291025,
  height: 0.7454938716654651}
- {id: 3, label: LEG_B, length: 0.19933152711683927, volume: 0.12812625384512502,
  height: 0.1998388396454473}
- {id: 4, label: BODY, length: 0.020050586982997453, volume: 0.010833221880433327,
  height: 0.8066971080669711}
- {id: 5, label: HEAD_UPARM, length: 0.08839817636067926, volume: 0.1420355757656814,
  height: 0.9109589041095891}
- {id: 6, label: ARM_B, length: 0.19905868607325922, volume: 0.11929918416477193,
  height: 0.7669759905729858}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
