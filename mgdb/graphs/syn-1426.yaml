id: syn-1426
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1690724102977764, volume: 0.09737730459620877, height: 0.697530864197531}
- {id: 1, label: LEG_B, length: 0.2372032628901053, volume: 0.23941833290054532, height: 0.3946581196581196}
- {id: 2, label: BODY, length: 0.08301507120599978, volume: 0.20020773824980523, height: 0.673344017094017}
- {id: 3, label: HEAD, length: 0.08896833106765173, volume: 0.11412620098675669, height: 0.8966817496229261}
- {id: 4, label: LEG_A, length: 0.26095003902258707, volume: 0.2561672292910932, height: 0.25393162393162394}
- {id: 5, label: ARM_A, length: 0.16079088551587975, volume: 0.09270319397559075,
  height: 0.7005494505494506}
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
