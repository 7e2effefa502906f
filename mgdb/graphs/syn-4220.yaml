id: syn-4220
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:360
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 360
nodes:
- {id: 0, label: HEAD, length: 0.08309630134862507, volume: 0.1209936928819668, height: 0.9057777777777778}
- {id: 1, label: ARM_A, length: 0.16210604864823816, volume: 0.0907452696614751, height: 0.8286868686868686}
- {id: 2, label: ARM_B, length: 0.19708279118135194, volume: 0.10644870639721973,
  height: 0.8209523809523809}
- {id: 3, label: BODY, length: 0.1320903937475654, volume: 0.3333762388981851, height: 0.6335185185185185}
- {id: 4, label: LEG_A, length: 0.20089562387229168, volume: 0.17325267087141202,
  height: 0.23419753086419756}
- {id: 5, label: LEG_B, length: 0.22472884120192774, volume: 0.1751834212897413, height: 0.21144444444444446}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
