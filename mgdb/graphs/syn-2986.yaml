id: syn-2986
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: reach_side_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: reach_side_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.15510420347644183, volume: 0.10046483730694258,
  height: 0.6121942573555476}
- {id: 1, label: HEAD, length: 0.0873579988420034, volume: 0.11815864447443397, height: 0.7905623787976729}
- {id: 2, label: BODY, length: 0.09324769752371918, volume: 0.1982306192832509, height: 0.5936220642102994}
- {id: 3, label: ARM_A, length: 0.1849320322970031, volume: 0.0956665167191483, height: 0.8564964447317389}
- {id: 4, label: LEG_B, length: 0.24398517465451303, volume: 0.2561103613735193, height: 0.24733237776716036}
- {id: 5, label: LEG_A, length: 0.23537289320631935, volume: 0.23136902084270508,
  height: 0.23977411477411478}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
