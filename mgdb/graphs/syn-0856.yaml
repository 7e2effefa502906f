id: syn-0856
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: t_pose~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: t_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.17478641087768654, volume: 0.0930836767604372, height: 0.8082539682539683}
- {id: 1, label: HEAD, length: 0.07509583884371715, volume: 0.1256047303350654, height: 0.9064625850340138}
- {id: 2, label: BODY, length: 0.01811564317016657, volume: 0.02848951800752553, height: 0.7904761904761906}
- {id: 3, label: LOWBODY, length: 0.07822674969555074, volume: 0.183390073463537,
  height: 0.6857142857142857}
- {id: 4, label: ARM_A, length: 0.19128541340771224, volume: 0.09487547034581617,
  height: 0.8034632034632033}
- {id: 5, label: LEG_B, length: 0.23873247226100386, volume: 0.2365167532700233, height: 0.2860465116279069}
- {id: 6, label: LEG_A, length: 0.2237574717441629, volume: 0.23803977781759542, height: 0.29285714285714276}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
