id: syn-2128
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1192867464368147, volume: 0.09829991281604185, height: 0.6902186974285027}
- {id: 1, label: LEG_B, length: 0.263551014355858, volume: 0.2507265329845975, height: 0.2744180866466199}
- {id: 2, label: HEAD_UPARM, length: 0.07915994110353239, volume: 0.15954664341761118,
  height: 0.8972602739726027}
- {id: 3, label: LOWBODY, length: 0.07733190724053712, volume: 0.1532258064516129,
  height: 0.6503587736464448}
- {id: 4, label: BODY, length: 0.026993030278952758, volume: 0.03363847718686429,
  height: 0.771689497716895}
- {id: 5, label: ARM_A, length: 0.15280137530753782, volume: 0.08958151700087184,
  height: 0.7069684335914234}
- {id: 6, label: LEG_A, length: 0.2808759852767672, volume: 0.21498111014240048, height: 0.24084329155736905}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
