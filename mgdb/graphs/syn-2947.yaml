id: syn-2947
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: a_pose~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: a_pose
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16331611368389282, volume: 0.09936040458128811,
  height: 0.8054034319094561}
- {id: 1, label: LEG_B, length: 0.23399381185049534, volume: 0.23196489662353117,
  height: 0.27141900937081664}
- {id: 2, label: BODY, length: 0.08009530971807104, volume: 0.2053398780306411, height: 0.6682284694332888}
- {id: 3, label: UNLABELED, length: 0.012746159558780066, volume: 0.009147701918786257,
  height: 0.783132530120482}
- {id: 4, label: HEAD, length: 0.08861679683865582, volume: 0.11349100104120186, height: 0.8975903614457832}
- {id: 5, label: LEG_A, length: 0.2495116027264176, volume: 0.24832663989290496, height: 0.26637160888451766}
- {id: 6, label: ARM_A, length: 0.17172020562368728, volume: 0.0923694779116466, height: 0.6995724834823163}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
