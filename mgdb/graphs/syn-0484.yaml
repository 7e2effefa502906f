id: syn-0484
topology: ARM+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2873865108300299, volume: 0.234805712387911, height: 0.2591540404040404}
- {id: 1, label: BODY_ARM, length: 0.08662234122769923, volume: 0.2272777593269124,
  height: 0.6597222222222222}
- {id: 2, label: ARM_A, length: 0.2301820867993802, volume: 0.10705192073508249, height: 0.6990740740740741}
- {id: 3, label: LEG_A, length: 0.2727876954970024, volume: 0.21432525185431198, height: 0.2777777777777778}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.12302136564588839, volume: 0.21653935569578214,
  height: 0.8819444444444445}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
