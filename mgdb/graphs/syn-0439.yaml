id: syn-0439
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.14919956823161096, volume: 0.09331694233348234,
  height: 0.6395238095238096}
- {id: 1, label: LOWBODY, length: 0.08108634427564466, volume: 0.20082700044702725,
  height: 0.5708994708994709}
- {id: 2, label: BODY, length: 0.01691086542900994, volume: 0.010281627179257935,
  height: 0.6726190476190476}
- {id: 3, label: HEAD, length: 0.06862169529068361, volume: 0.11421546714349576, height: 0.761904761904762}
- {id: 4, label: LEG_B, length: 0.23640926636432258, volume: 0.23725972284309343,
  height: 0.22766703580657066}
- {id: 5, label: ARM_A, length: 0.1934799763954777, volume: 0.10259275815824766, height: 0.8188244047619048}
- {id: 6, label: LEG_A, length: 0.2542922840132504, volume: 0.2415064818953956, height: 0.22438672438672438}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 5]
- [4, 6]
