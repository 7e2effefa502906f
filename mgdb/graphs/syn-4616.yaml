id: syn-4616
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3345
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3345
nodes:
- {id: 0, label: LEG_B, length: 0.36285635076833717, volume: 0.2414142877843791, height: 0.279209160851673}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.29279391097664054, volume: 0.4983335748442255,
  height: 0.7837219935985368}
- {id: 2, label: LEG_A, length: 0.3443497382550223, volume: 0.26025213737139546, height: 0.26628943758573387}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
