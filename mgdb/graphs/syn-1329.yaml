id: syn-1329
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.13640183738531164, volume: 0.09629532317393588,
  height: 0.7135740971357409}
- {id: 1, label: HEAD, length: 0.08060609830236723, volume: 0.1246715712033631, height: 0.9038051750380517}
- {id: 2, label: LEG_B, length: 0.2628777329983461, volume: 0.24421965317919073, height: 0.2509386098427193}
- {id: 3, label: LOWBODY, length: 0.08368810323026857, volume: 0.20336311087756173,
  height: 0.6638127853881279}
- {id: 4, label: BODY, length: 0.01748571860839232, volume: 0.014976353126642142,
  height: 0.7838660578386606}
- {id: 5, label: ARM_A, length: 0.1550555246150911, volume: 0.08788754598003151, height: 0.7132800608828006}
- {id: 6, label: LEG_A, length: 0.26388498486022294, volume: 0.22858644245927479,
  height: 0.24429223744292225}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
