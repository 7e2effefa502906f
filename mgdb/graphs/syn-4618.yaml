id: syn-4618
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3705
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3705
nodes:
- {id: 0, label: LEG_A, length: 0.035725057677675615, volume: 0.01777277840269966,
  height: 0.35217163788592365}
- {id: 1, label: LEG_B, length: 0.21174317674078627, volume: 0.23727034120734908,
  height: 0.24269347673602992}
- {id: 2, label: BODY, length: 0.07461445537442075, volume: 0.1916010498687664, height: 0.5776098901098901}
- {id: 3, label: LEG_B, length: 0.05015597283807656, volume: 0.0951631046119235, height: 0.4443223443223443}
- {id: 4, label: LEG_A, length: 0.18717798898078816, volume: 0.12313460817397824,
  height: 0.1697489502367551}
- {id: 5, label: ARM_B, length: 0.1559851149804966, volume: 0.10213723284589425, height: 0.7908424908424908}
- {id: 6, label: HEAD, length: 0.09641742536760405, volume: 0.1424821897262842, height: 0.7851648351648352}
- {id: 7, label: ARM_A, length: 0.18818080804015208, volume: 0.09043869516310461,
  height: 0.8232600732600732}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [5, 6]
- [5, 7]
- [6, 7]
