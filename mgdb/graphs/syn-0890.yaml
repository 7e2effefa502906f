id: syn-0890
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: squat~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: squat
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1930966906928533, volume: 0.09027538726333907, height: 0.905493951612903}
- {id: 1, label: LEG_B, length: 0.20185957749221128, volume: 0.2677280550774527, height: 0.30694037145650044}
- {id: 2, label: BODY, length: 0.04195162061597237, volume: 0.03158347676419966, height: 0.802995391705069}
- {id: 3, label: LOWBODY, length: 0.06946649991633237, volume: 0.1542168674698795,
  height: 0.6147642679900744}
- {id: 4, label: LEG_A, length: 0.21931116077816712, volume: 0.2674698795180723, height: 0.2606112054329372}
- {id: 5, label: LOWBODY, length: 0.06678600330267498, volume: 0.043373493975903614,
  height: 0.741263440860215}
- {id: 6, label: HEAD, length: 0.04502013979952341, volume: 0.0819277108433735, height: 0.9112903225806451}
- {id: 7, label: ARM_A, length: 0.16250830740226524, volume: 0.0634251290877797, height: 0.8793103448275862}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [6, 7]
