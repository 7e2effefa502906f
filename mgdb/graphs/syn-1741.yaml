id: syn-1741
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.22584599502288238, volume: 0.26262149664999523,
  height: 0.24879482657260438}
- {id: 1, label: LOWBODY, length: 0.07466231723805497, volume: 0.1774087005756346,
  height: 0.537037037037037}
- {id: 2, label: ARM_B, length: 0.17860599654938633, volume: 0.08266490516183825,
  height: 0.8362139917695471}
- {id: 3, label: LEG_A, length: 0.22638447040190338, volume: 0.23383976597150138,
  height: 0.2251028806584362}
- {id: 4, label: BODY, length: 0.020900064501732943, volume: 0.02519581013494385,
  height: 0.647119341563786}
- {id: 5, label: HEAD, length: 0.08086342845270389, volume: 0.11465509106350853, height: 0.7530864197530863}
- {id: 6, label: ARM_A, length: 0.19273772783333593, volume: 0.10361423044257809,
  height: 0.7425411522633744}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
