id: syn-0881
topology: ARM+BODY+HEAD_UPARMS_BODY+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24418542758271636, volume: 0.1947985721570627, height: 0.29886636894537966}
- {id: 1, label: ARM_A, length: 0.2169666261489026, volume: 0.17499575046744859, height: 0.7179186228482003}
- {id: 2, label: BODY, length: 0.07257425101858184, volume: 0.1276559578446371, height: 0.703286384976526}
- {id: 3, label: LEG_A, length: 0.22895193676021175, volume: 0.21528131905490397,
  height: 0.2957746478873239}
- {id: 4, label: LOWARM_A, length: 0.0999539787315694, volume: 0.08108108108108109,
  height: 0.6284820031298904}
- {id: 5, label: HEAD_UPARMS_BODY, length: 0.09045083173408255, volume: 0.20185279619241883,
  height: 0.9014084507042254}
- {id: 6, label: UNLABELED, length: 0.027210474710277054, volume: 0.0029746727859935405,
  height: 0.5868544600938967}
- {id: 7, label: UNLABELED, length: 0.019706473313658344, volume: 0.00135985041645419,
  height: 0.6208920187793427}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
- [4, 7]
- [6, 7]
