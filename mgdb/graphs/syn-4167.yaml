id: syn-4167
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_A, length: 0.18121148174172033, volume: 0.08506442282408626,
  height: 0.9032967032967032}
- {id: 1, label: BODY, length: 0.021590750072341666, volume: 0.019326847225874313,
  height: 0.8294871794871793}
- {id: 2, label: HEAD, length: 0.06757076387496525, volume: 0.11043912700499607, height: 0.9282051282051281}
- {id: 3, label: LEG_A, length: 0.19676410395014174, volume: 0.1655272153562977, height: 0.24527472527472524}
- {id: 4, label: BODY_LEGS, length: 0.12142539210705565, volume: 0.35340520641598744,
  height: 0.6389277389277388}
- {id: 5, label: LEG_B, length: 0.19115251654675255, volume: 0.1590849329476729, height: 0.2325274725274725}
- {id: 6, label: ARM_B, length: 0.19507584478188084, volume: 0.10649487246910336,
  height: 0.8791855203619908}
- {id: 7, label: UNLABELED, length: 0.02520914692514194, volume: 0.0006573757559821195,
  height: 0.9679487179487178}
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
- [6, 7]
