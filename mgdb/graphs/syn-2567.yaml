id: syn-2567
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.014349011151966073, volume: 0.0007484229658932962,
  height: 0.9591836734693877}
- {id: 1, label: UNLABELED, length: 0.022393247172628635, volume: 0.0020314337645675187,
  height: 0.9795918367346939}
- {id: 2, label: ARM_B, length: 0.15151971858909652, volume: 0.08136426814925693,
  height: 0.8213070942662779}
- {id: 3, label: LEG_B, length: 0.23887724079366304, volume: 0.25082861114081045,
  height: 0.2408424908424908}
- {id: 4, label: BODY, length: 0.08120776233840071, volume: 0.21062760611568482, height: 0.5867346938775511}
- {id: 5, label: UNLABELED, length: 0.012367826143370335, volume: 0.009622580990056667,
  height: 0.6927437641723355}
- {id: 6, label: HEAD, length: 0.06882707783780194, volume: 0.11771624077835988, height: 0.7755102040816326}
- {id: 7, label: LEG_A, length: 0.2303872424831604, volume: 0.2323318721265904, height: 0.24149659863945575}
- {id: 8, label: ARM_A, length: 0.1800708734899123, volume: 0.09472896396878007, height: 0.836734693877551}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
