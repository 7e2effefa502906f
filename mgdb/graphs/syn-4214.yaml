id: syn-4214
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.19096613208418878, volume: 0.09264666843642157,
  height: 0.6962962962962963}
- {id: 1, label: BODY_LEGS, length: 0.17332373068884319, volume: 0.49057605521635256,
  height: 0.5694444444444445}
- {id: 2, label: BODY, length: 0.021155738299975736, volume: 0.015264135917175473,
  height: 0.7847222222222222}
- {id: 3, label: HEAD, length: 0.07794849255103106, volume: 0.10817626758693923, height: 0.9027777777777778}
- {id: 4, label: ARM_A, length: 0.17769446455932456, volume: 0.09251393681975047,
  height: 0.7640603566529492}
- {id: 5, label: LEG_B, length: 0.15884583462228502, volume: 0.0995487125033183, height: 0.1815134099616858}
- {id: 6, label: LEG_A, length: 0.17275924330443596, volume: 0.10021237058667376,
  height: 0.19444444444444442}
- {id: 7, label: UNLABELED, length: 0.027306363889915523, volume: 0.0010618529333687285,
  height: 0.6203703703703703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 7]
- [5, 6]
