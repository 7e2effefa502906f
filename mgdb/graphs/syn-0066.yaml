id: syn-0066
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: lunge_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: lunge_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1949127310131561, volume: 0.09730250481695567, height: 0.8723076923076923}
- {id: 1, label: BODY, length: 0.08451732786836456, volume: 0.212106615285806, height: 0.639423076923077}
- {id: 2, label: HEAD, length: 0.08417458000248937, volume: 0.11673089274245342, height: 0.8912820512820513}
- {id: 3, label: LEG_B, length: 0.22457012126170234, volume: 0.2360308285163776, height: 0.2868778280542987}
- {id: 4, label: ARM_A, length: 0.1713657929065655, volume: 0.08542068079640333, height: 0.893846153846154}
- {id: 5, label: LEG_A, length: 0.24045944694772212, volume: 0.2524084778420038, height: 0.25269230769230766}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
