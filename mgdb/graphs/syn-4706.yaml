id: syn-4706
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2085
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2085
nodes:
- {id: 0, label: BODY_LEGS, length: 0.1449743381456961, volume: 0.37463810075275045,
  height: 0.6130952380952382}
- {id: 1, label: LEG_B, length: 0.20750695335469918, volume: 0.14888535031847133,
  height: 0.20499419279907088}
- {id: 2, label: LEG_A, length: 0.19445337990836223, volume: 0.1448320787492762, height: 0.20441347270615562}
- {id: 3, label: UNLABELED, length: 0.011141921874479165, volume: 0.009481760277938622,
  height: 0.7976190476190477}
- {id: 4, label: ARM_A, length: 0.18675510939617387, volume: 0.10082513028372901,
  height: 0.9142857142857144}
- {id: 5, label: ARM_B, length: 0.17687862508579663, volume: 0.10191082802547771,
  height: 0.7073732718894009}
- {id: 6, label: HEAD, length: 0.07828967223479295, volume: 0.11942675159235669, height: 0.8988095238095238}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
