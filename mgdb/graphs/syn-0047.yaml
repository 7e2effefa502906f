id: syn-0047
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16258030198043977, volume: 0.09422958870472682,
  height: 0.7285798122065729}
- {id: 1, label: LEG_B, length: 0.2190406060031216, volume: 0.2351135666052793, height: 0.31602951039570754}
- {id: 2, label: BODY, length: 0.09178743847026465, volume: 0.21992019643953345, height: 0.6697476525821596}
- {id: 3, label: HEAD, length: 0.08669029520614711, volume: 0.10942295887047268, height: 0.9069416498993964}
- {id: 4, label: LEG_A, length: 0.26766350923109355, volume: 0.24248004910988336,
  height: 0.25239844866299244}
- {id: 5, label: ARM_A, length: 0.17223784910893314, volume: 0.09883364027010437,
  height: 0.7509128847157016}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
