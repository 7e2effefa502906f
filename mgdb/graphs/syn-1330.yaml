id: syn-1330
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24256963031773765, volume: 0.22523117569352713,
  height: 0.291995877705256}
- {id: 1, label: LOWBODY, length: 0.0866537500317574, volume: 0.21017173051519156,
  height: 0.6549295774647887}
- {id: 2, label: LEG_A, length: 0.25318400202980096, volume: 0.23645970937912816,
  height: 0.25602503912363067}
- {id: 3, label: ARM_B, length: 0.1882282286407958, volume: 0.10224570673712023, height: 0.6808978873239436}
- {id: 4, label: BODY, length: 0.02007894947336166, volume: 0.02932628797886394, height: 0.7816901408450704}
- {id: 5, label: HEAD, length: 0.0753804344289532, volume: 0.11136063408190225, height: 0.9014084507042254}
- {id: 6, label: ARM_A, length: 0.13390500507759334, volume: 0.08520475561426685,
  height: 0.6657638136511376}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
