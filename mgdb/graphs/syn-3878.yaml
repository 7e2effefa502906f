id: syn-3878
topology: ARM*2+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1110
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1110
nodes:
- {id: 0, label: LEG_A, length: 0.06459266118973546, volume: 0.04679178290641644,
  height: 0.24107142857142852}
- {id: 1, label: BODY_LEGS, length: 0.2441881537505153, volume: 0.5159776819680446,
  height: 0.6017316017316018}
- {id: 2, label: BODY_LEGS, length: 0.12906620844929348, volume: 0.1160284047679432,
  height: 0.1526785714285714}
- {id: 3, label: ARM_A, length: 0.22667716271667837, volume: 0.10258686279482629,
  height: 0.7461734693877553}
- {id: 4, label: ARM_B, length: 0.22040992631021097, volume: 0.09688054780623892,
  height: 0.7602040816326533}
- {id: 5, label: HEAD, length: 0.11506588758356634, volume: 0.12173471975653057, height: 0.9118303571428572}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
