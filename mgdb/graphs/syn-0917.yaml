id: syn-0917
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2914364812915936, volume: 0.22932931156848824, height: 0.25894360269360267}
- {id: 1, label: BODY_ARM, length: 0.10170303582787496, volume: 0.24520936834634488,
  height: 0.6730324074074074}
- {id: 2, label: ARM_A, length: 0.23267151632106806, volume: 0.10574875798438606,
  height: 0.6948529411764706}
- {id: 3, label: LEG_A, length: 0.26309613335935117, volume: 0.23154719659332854,
  height: 0.28483796296296304}
- {id: 4, label: HEAD_UPARM, length: 0.11109283320011226, volume: 0.18816536550745205,
  height: 0.888888888888889}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
