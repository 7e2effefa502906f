id: syn-2967
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17866304914796433, volume: 0.09480190646410486,
  height: 0.6907828282828283}
- {id: 1, label: UNLABELED, length: 0.01396326836127501, volume: 0.00945784927018171,
  height: 0.777777777777778}
- {id: 2, label: HEAD, length: 0.08334128110011428, volume: 0.12101578790586834, height: 0.8997549019607844}
- {id: 3, label: BODY, length: 0.07398801114982184, volume: 0.18379505510872804, height: 0.6625000000000001}
- {id: 4, label: LEG_B, length: 0.2443331701446476, volume: 0.25729818290140005, height: 0.28203125}
- {id: 5, label: ARM_A, length: 0.1704284988005367, volume: 0.11371760500446829, height: 0.6879032258064517}
- {id: 6, label: LEG_A, length: 0.23528272129564012, volume: 0.21991361334524873,
  height: 0.28058510638297873}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
