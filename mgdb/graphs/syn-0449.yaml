id: syn-0449
topology: ARM+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: knee_raised_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: knee_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.0913260412457485, volume: 0.14923631735256684,
  height: 0.9100650593187907}
- {id: 1, label: BODY_UPARM, length: 0.10617831852600348, volume: 0.24745439117522278,
  height: 0.6940298507462687}
- {id: 2, label: LEG_B, length: 0.3107235363281944, volume: 0.2804412388629614, height: 0.25731806085849807}
- {id: 3, label: ARM_A, length: 0.19592437989834233, volume: 0.08018667798048368,
  height: 0.8407960199004975}
- {id: 4, label: LEG_A, length: 0.2958477240017113, volume: 0.24268137462876543, height: 0.4582217119530554}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
