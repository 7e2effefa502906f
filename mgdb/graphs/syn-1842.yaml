id: syn-1842
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18652689206920164, volume: 0.11098310291858679,
  height: 0.5987460815047022}
- {id: 1, label: HEAD, length: 0.08196868368959385, volume: 0.11923963133640554, height: 0.7578544061302682}
- {id: 2, label: BODY, length: 0.08310047103751449, volume: 0.19998079877112135, height: 0.5692049808429118}
- {id: 3, label: LEG_B, length: 0.21518376377511836, volume: 0.23243087557603687,
  height: 0.25297180469594255}
- {id: 4, label: ARM_A, length: 0.1680848483394725, volume: 0.09591013824884792, height: 0.8386841062227506}
- {id: 5, label: LEG_A, length: 0.26513534108909925, volume: 0.24145545314900152,
  height: 0.2216515855547403}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
