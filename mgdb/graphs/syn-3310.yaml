id: syn-3310
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: hand_on_belly_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
nodes:
- {id: 0, label: ARM_A, length: 0.22138599038834117, volume: 0.11507332805939269,
  height: 0.7242302543507361}
- {id: 1, label: LEG_B, length: 0.2923501092123674, volume: 0.25290573845311265, height: 0.2676365840721376}
- {id: 2, label: BODY_ARM, length: 0.08533768336074864, volume: 0.19643400474654657,
  height: 0.6742263170328372}
- {id: 3, label: HEAD_UPARM, length: 0.11479218166330799, volume: 0.199050690683381,
  height: 0.8855421686746988}
- {id: 4, label: LEG_A, length: 0.2861340353752348, volume: 0.2365362380575671, height: 0.2621254247760272}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
