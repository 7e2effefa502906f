id: syn-0083
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1423874813116644, volume: 0.09530261969286359, height: 0.6861111111111113}
- {id: 1, label: BODY, length: 0.09152396065709953, volume: 0.17901234567901234, height: 0.6537037037037038}
- {id: 2, label: HEAD, length: 0.10395897223714858, volume: 0.16124661246612465, height: 0.8880718954248364}
- {id: 3, label: LEG_B, length: 0.27237180228410807, volume: 0.25383920505871727,
  height: 0.27716049382716046}
- {id: 4, label: ARM_A, length: 0.13970659075057446, volume: 0.11171333935561578,
  height: 0.7228835978835978}
- {id: 5, label: LEG_A, length: 0.25005119275940507, volume: 0.19888587774766636,
  height: 0.2588383838383838}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
