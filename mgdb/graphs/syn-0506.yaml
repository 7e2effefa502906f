id: syn-0506
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.22507416917631484, volume: 0.09996764801035266,
  height: 0.6904761904761906}
- {id: 1, label: LEG_A, length: 0.19415012747298244, volume: 0.09619324921816026,
  height: 0.1864761904761905}
- {id: 2, label: BODY_LEGS, length: 0.22204810918477405, volume: 0.5562385420036667,
  height: 0.5782539682539684}
- {id: 3, label: LEG_B, length: 0.23640758446405946, volume: 0.09878140838994934,
  height: 0.1499231950844855}
- {id: 4, label: HEAD_UPARM, length: 0.1223200097018692, volume: 0.14881915237787124,
  height: 0.8928571428571429}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
