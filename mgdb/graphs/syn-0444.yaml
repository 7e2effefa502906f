id: syn-0444
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.028817403167688854, volume: 0.001072041166380789,
  height: 0.5742857142857144}
- {id: 1, label: ARM_B, length: 0.1202750320476021, volume: 0.08447684391080616, height: 0.6892857142857144}
- {id: 2, label: LEG_B, length: 0.25392716749148053, volume: 0.24003001715265865,
  height: 0.2654761904761905}
- {id: 3, label: HEAD_UPARM, length: 0.08990505914247293, volume: 0.15909090909090906,
  height: 0.8857142857142858}
- {id: 4, label: LOWBODY, length: 0.07047536843618755, volume: 0.172598627787307,
  height: 0.6493197278911564}
- {id: 5, label: BODY, length: 0.014408701583844398, volume: 0.01147084048027444,
  height: 0.7571428571428572}
- {id: 6, label: ARM_A, length: 0.17077900903073948, volume: 0.10698970840480274,
  height: 0.6961538461538462}
- {id: 7, label: LEG_A, length: 0.25141225909998416, volume: 0.22427101200686106,
  height: 0.25215419501133784}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
