id: syn-0088
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: hand_on_belly_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: forearm_on_body
  seed: 1
  index: 2
  pose: hand_on_belly_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2966641812379539, volume: 0.24563610630602295, height: 0.26836861768368614}
- {id: 1, label: ARM_A, length: 0.20702066749589587, volume: 0.08397546784085548,
  height: 0.6977463543968182}
- {id: 2, label: BODY_ARM, length: 0.10753883449517035, volume: 0.29186979084761755,
  height: 0.678082191780822}
- {id: 3, label: LEG_A, length: 0.27799085972142346, volume: 0.22016040257902186,
  height: 0.2876712328767123}
- {id: 4, label: HEAD_UPARM, length: 0.11078545704955639, volume: 0.15835823242648214,
  height: 0.8972602739726028}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
