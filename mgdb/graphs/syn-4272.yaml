id: syn-4272
topology: ARM+BODY_LEGS+BODY_UPARM+HEAD_UPARMS_BODY+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 570
nodes:
- {id: 0, label: LOWARM_A, length: 0.12622137320919352, volume: 0.06983713355048861,
  height: 0.5852739726027395}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.1039579119880831, volume: 0.21159609120521172,
  height: 0.8901423583131883}
- {id: 2, label: BODY_LEGS, length: 0.5644253445058979, volume: 0.4660586319218241,
  height: 0.2829064919594997}
- {id: 3, label: BODY_UPARM, length: 0.07207899338136091, volume: 0.1332899022801303,
  height: 0.6851071303126097}
- {id: 4, label: ARM_A, length: 0.1333163769154645, volume: 0.11921824104234527, height: 0.7127258288663888}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
