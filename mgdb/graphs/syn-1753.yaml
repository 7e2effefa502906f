id: syn-1753
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 0
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.21448117085576773, volume: 0.1733102253032929, height: 0.682426948051948}
- {id: 1, label: LEG_B, length: 0.29040622470533284, volume: 0.1794627383015598, height: 0.2623652942801878}
- {id: 2, label: BODY_ARM, length: 0.12078230100124203, volume: 0.2616117850953206,
  height: 0.6879699248120299}
- {id: 3, label: LEG_A, length: 0.2779127611187305, volume: 0.222790294627383, height: 0.2861471861471861}
- {id: 4, label: HEAD_UPARM, length: 0.09641754231892695, volume: 0.16282495667244368,
  height: 0.9025974025974025}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
