id: syn-1781
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.17108562528000873, volume: 0.12725225225225226,
  height: 0.8289738430583501}
- {id: 1, label: LEG_B, length: 0.2620907272608994, volume: 0.24230480480480485, height: 0.3048708920187794}
- {id: 2, label: BODY, length: 0.06814225596933685, volume: 0.17135885885885888, height: 0.7323943661971833}
- {id: 3, label: HEAD_UPARM, length: 0.23004539500210386, volume: 0.21330705705705708,
  height: 0.9418087472201631}
- {id: 4, label: LEG_A, length: 0.26863599648765124, volume: 0.24577702702702703,
  height: 0.30457746478873243}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
