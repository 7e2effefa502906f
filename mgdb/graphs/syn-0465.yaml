id: syn-0465
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1837640619296487, volume: 0.10672241170645835, height: 0.5745428973277076}
- {id: 1, label: HEAD, length: 0.07788013392182608, volume: 0.11970513807899659, height: 0.7603375527426159}
- {id: 2, label: LOWBODY, length: 0.07035622451842478, volume: 0.16624491143140058,
  height: 0.557611165206102}
- {id: 3, label: BODY, length: 0.022348439857290996, volume: 0.03388711629442183,
  height: 0.6635021097046413}
- {id: 4, label: ARM_A, length: 0.17601178935069214, volume: 0.08185719000990208,
  height: 0.8462259728082512}
- {id: 5, label: LEG_B, length: 0.21780867304121854, volume: 0.24777203212674664,
  height: 0.24683544303797464}
- {id: 6, label: LEG_A, length: 0.25183067738089865, volume: 0.24381120035207396,
  height: 0.2236286919831224}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
