id: syn-0068
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16773670580268193, volume: 0.09669330825889359,
  height: 0.6203252032520323}
- {id: 1, label: LOWBODY, length: 0.09653916590976373, volume: 0.23711017081962074,
  height: 0.6214729794356768}
- {id: 2, label: LEG_B, length: 0.23009219098915903, volume: 0.22457295094812724,
  height: 0.2590281716770657}
- {id: 3, label: BODY, length: 0.014877186271511382, volume: 0.011753643629525152,
  height: 0.7330623306233062}
- {id: 4, label: HEAD, length: 0.06704157718772892, volume: 0.11048425011753643, height: 0.8224932249322493}
- {id: 5, label: LEG_A, length: 0.24212405595101308, volume: 0.24102805202946248,
  height: 0.26201034737620105}
- {id: 6, label: ARM_A, length: 0.15528376033102145, volume: 0.07726061745807866,
  height: 0.8557794273594911}
- {id: 7, label: UNLABELED, length: 0.026305357557120608, volume: 0.0010970067387556807,
  height: 0.9918699186991871}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
