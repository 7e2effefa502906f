id: syn-1729
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.08811224352473467, volume: 0.14255784295864457,
  height: 0.9139194139194139}
- {id: 1, label: BODY_ARM, length: 0.11015218110443557, volume: 0.2595190380761523,
  height: 0.7005602240896357}
- {id: 2, label: LEG_B, length: 0.31344413715743386, volume: 0.27035889961741666,
  height: 0.26801242236024847}
- {id: 3, label: ARM_A, length: 0.21585595401285274, volume: 0.08544361450173073,
  height: 0.8445468509984639}
- {id: 4, label: LEG_A, length: 0.2724354842005432, volume: 0.24212060484605577, height: 0.46968641114982573}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
