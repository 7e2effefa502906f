id: syn-0063
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: kick_r~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: kick_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.176710386930291, volume: 0.10905961508371148, height: 0.7955138236828379}
- {id: 1, label: LEG_B, length: 0.24136708515072391, volume: 0.25817555938037867,
  height: 0.38762489466714833}
- {id: 2, label: BODY, length: 0.0804171502365279, volume: 0.19683930527304022, height: 0.662284820031299}
- {id: 3, label: HEAD, length: 0.09128868989994492, volume: 0.11703958691910499, height: 0.8934859154929576}
- {id: 4, label: ARM_A, length: 0.1601934338894462, volume: 0.09216085119699578, height: 0.7475622968580715}
- {id: 5, label: LEG_A, length: 0.2500232538930661, volume: 0.2267250821467689, height: 0.24423578508085547}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
