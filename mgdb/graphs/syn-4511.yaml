id: syn-4511
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1815
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1815
nodes:
- {id: 0, label: ARM_B, length: 0.14023882690582856, volume: 0.0771711958713007, height: 0.71005291005291}
- {id: 1, label: BODY, length: 0.0300648781502239, volume: 0.032739295218127566, height: 0.554074074074074}
- {id: 2, label: HEAD, length: 0.07705481974944724, volume: 0.11491008789613741, height: 0.7333333333333334}
- {id: 3, label: LEG_B, length: 0.23850680340367605, volume: 0.21417627610676557,
  height: 0.1245614035087719}
- {id: 4, label: LOWBODY, length: 0.08045563772706789, volume: 0.2386904281912749,
  height: 0.3584045584045585}
- {id: 5, label: LEG_A, length: 0.22986207054998856, volume: 0.21869204096443834,
  height: 0.15308641975308637}
- {id: 6, label: ARM_A, length: 0.2038169635137678, volume: 0.10362067575195548, height: 0.7581839904420551}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
