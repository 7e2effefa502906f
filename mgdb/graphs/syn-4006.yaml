id: syn-4006
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 450
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1301533789023744, volume: 0.3571331429348565,
  height: 0.6390550239234447}
- {id: 1, label: LEG_A, length: 0.22329865725632891, volume: 0.1728546171630627, height: 0.24999999999999997}
- {id: 2, label: LEG_B, length: 0.20780776882694504, volume: 0.1627906976744186, height: 0.33088235294117646}
- {id: 3, label: ARM_A, length: 0.188106956436562, volume: 0.0938392492860057, height: 0.7892614601018676}
- {id: 4, label: ARM_B, length: 0.16105172779406499, volume: 0.09900720794233646,
  height: 0.8012013729977115}
- {id: 5, label: HEAD, length: 0.08958151078372471, volume: 0.11437508499932, height: 0.9065789473684208}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
