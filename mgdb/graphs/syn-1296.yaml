id: syn-1296
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18670706514587476, volume: 0.09795081967213114,
  height: 0.8084693084693084}
- {id: 1, label: LEG_B, length: 0.20791319707026298, volume: 0.24931693989071035,
  height: 0.4687304565353346}
- {id: 2, label: BODY, length: 0.07116279173193826, volume: 0.18060109289617485, height: 0.6675213675213676}
- {id: 3, label: HEAD, length: 0.09176195242551356, volume: 0.1174863387978142, height: 0.8903133903133903}
- {id: 4, label: LEG_A, length: 0.2557479284805356, volume: 0.26147540983606554, height: 0.26018099547511314}
- {id: 5, label: ARM_A, length: 0.18670706514587476, volume: 0.09316939890710381,
  height: 0.8084693084693084}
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
