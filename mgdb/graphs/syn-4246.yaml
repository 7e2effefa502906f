id: syn-4246
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 480
nodes:
- {id: 0, label: LEG_B, length: 0.24674455301609224, volume: 0.24372948128693367,
  height: 0.2772131887985546}
- {id: 1, label: ARM_B, length: 0.17269508468223102, volume: 0.09757058437294813,
  height: 0.683531746031746}
- {id: 2, label: BODY, length: 0.09472359947969568, volume: 0.206172028890348, height: 0.6669389978213507}
- {id: 3, label: LEG_A, length: 0.2446854436510404, volume: 0.24136572554169403, height: 0.2676366843033509}
- {id: 4, label: HEAD, length: 0.07853366618493293, volume: 0.11503611293499671, height: 0.901851851851852}
- {id: 5, label: ARM_A, length: 0.16261765298600767, volume: 0.09612606697307945,
  height: 0.7083333333333334}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
