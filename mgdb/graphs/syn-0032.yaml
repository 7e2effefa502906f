id: syn-0032
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23839590664893875, volume: 0.23332800255877179,
  height: 0.3014238494787694}
- {id: 1, label: LOWBODY, length: 0.09421589630886683, volume: 0.21189828882136574,
  height: 0.6878019323671498}
- {id: 2, label: ARM_B, length: 0.1671135285593726, volume: 0.09355509355509356, height: 0.7948717948717949}
- {id: 3, label: LEG_A, length: 0.23898302951229988, volume: 0.24484247561170638,
  height: 0.276435856146001}
- {id: 4, label: BODY, length: 0.010969072093200104, volume: 0.01983048136894291,
  height: 0.8019323671497584}
- {id: 5, label: HEAD, length: 0.08487981234005218, volume: 0.1125859587398049, height: 0.9082125603864734}
- {id: 6, label: ARM_A, length: 0.16544275453726962, volume: 0.08395969934431473,
  height: 0.7611379495437466}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
