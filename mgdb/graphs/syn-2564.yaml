id: syn-2564
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.24957933984009847, volume: 0.2358604091456077, height: 0.30691530691530694}
- {id: 1, label: ARM_B, length: 0.1561091886736656, volume: 0.08128213543375999, height: 0.8026556776556774}
- {id: 2, label: LOWBODY, length: 0.07858621184376545, volume: 0.19133574007220217,
  height: 0.685363247863248}
- {id: 3, label: BODY, length: 0.025273815891273605, volume: 0.037632644130839076,
  height: 0.8141025641025641}
- {id: 4, label: HEAD, length: 0.07178663427852686, volume: 0.11136637129416914, height: 0.9230769230769231}
- {id: 5, label: LEG_A, length: 0.24903735100677546, volume: 0.24122087298982606,
  height: 0.277008547008547}
- {id: 6, label: ARM_A, length: 0.16962745846589466, volume: 0.10130182693359589,
  height: 0.7769230769230768}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
