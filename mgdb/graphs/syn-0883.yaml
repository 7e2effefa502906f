id: syn-0883
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03248909264360635, volume: 0.0016420361247947454,
  height: 0.5619047619047619}
- {id: 1, label: ARM_B, length: 0.16015938310975122, volume: 0.10399562123700054,
  height: 0.7225198412698411}
- {id: 2, label: HEAD, length: 0.09455805155788842, volume: 0.13638022258711913, height: 0.9049107142857141}
- {id: 3, label: LEG_B, length: 0.23663283961160636, volume: 0.2816091954022988, height: 0.2929705215419501}
- {id: 4, label: BODY, length: 0.06901807250357037, volume: 0.15681444991789817, height: 0.6795634920634921}
- {id: 5, label: ARM_A, length: 0.1645188643789561, volume: 0.10691479656996898, height: 0.7607142857142857}
- {id: 6, label: LEG_A, length: 0.19609007550904328, volume: 0.21018062397372742,
  height: 0.45914786967418547}
- {id: 7, label: UNLABELED, length: 0.016490661809899207, volume: 0.0008210180623973727,
  height: 0.5928571428571427}
- {id: 8, label: UNLABELED, length: 0.030042958875678774, volume: 0.0016420361247947454,
  height: 0.5880952380952381}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 8]
- [7, 8]
