id: syn-2620
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.31575121523496946, volume: 0.2671051235812029, height: 0.27059364933271973}
- {id: 1, label: BODY_ARM, length: 0.11283878606797224, volume: 0.2704996287259998,
  height: 0.6953359007274283}
- {id: 2, label: ARM_A, length: 0.1924707087322405, volume: 0.08921183833669248, height: 0.7385260949383687}
- {id: 3, label: LEG_A, length: 0.2865462067335145, volume: 0.23072027156041158, height: 0.2987804878048781}
- {id: 4, label: HEAD_UPARM, length: 0.0923930832313034, volume: 0.14246313779569322,
  height: 0.908028455284553}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
