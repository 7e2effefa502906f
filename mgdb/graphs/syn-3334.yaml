id: syn-3334
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16199492114173356, volume: 0.117999525391552, height: 0.7325320512820513}
- {id: 1, label: LEG_B, length: 0.2479284981154757, volume: 0.21440436639772192, height: 0.2794444444444445}
- {id: 2, label: LOWBODY, length: 0.08539111317635274, volume: 0.2033697199810157,
  height: 0.644212962962963}
- {id: 3, label: BODY, length: 0.02944709193063113, volume: 0.04431656383483627, height: 0.7883333333333333}
- {id: 4, label: LEG_A, length: 0.24967307395967683, volume: 0.2332700522069293, height: 0.23825000000000007}
- {id: 5, label: HEAD, length: 0.07959469584626538, volume: 0.11337209302325583, height: 0.9122222222222223}
- {id: 6, label: ARM_A, length: 0.14597060582986449, volume: 0.07326767916468914,
  height: 0.7533333333333333}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
