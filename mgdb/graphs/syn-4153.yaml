id: syn-4153
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.20585620325028217, volume: 0.10796203532823623,
  height: 0.7387820512820513}
- {id: 1, label: LEG_B, length: 0.20436812204371593, volume: 0.16635908252043238,
  height: 0.19490740740740745}
- {id: 2, label: BODY_LEGS, length: 0.12234232376356727, volume: 0.33772739256525175,
  height: 0.5621376811594203}
- {id: 3, label: BODY, length: 0.016831383896432236, volume: 0.026759820722383337,
  height: 0.71875}
- {id: 4, label: HEAD, length: 0.06807984246829833, volume: 0.11573952016873187, height: 0.8187500000000001}
- {id: 5, label: LEG_A, length: 0.19175762039155056, volume: 0.15686791457948854,
  height: 0.22398989898989902}
- {id: 6, label: ARM_A, length: 0.19076450418615343, volume: 0.08858423411547586,
  height: 0.8733333333333334}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
