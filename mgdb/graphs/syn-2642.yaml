id: syn-2642
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-2
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 2
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_LEGS, length: 0.08212742112125722, volume: 0.19334677419354837,
  height: 0.4814814814814815}
- {id: 1, label: LEG_B, length: 0.21758961077063232, volume: 0.10252016129032257,
  height: 0.1715399610136453}
- {id: 2, label: LEG_A, length: 0.219871053082957, volume: 0.12056451612903225, height: 0.17951284617951285}
- {id: 3, label: ARM_A, length: 0.20308737677060731, volume: 0.10514112903225806,
  height: 0.6836117162914549}
- {id: 4, label: BODY_ARM, length: 0.09806767520777603, volume: 0.22933467741935484,
  height: 0.6671508109416607}
- {id: 5, label: LOWARM_A, length: 0.05419490351845179, volume: 0.08810483870967742,
  height: 0.5528120713305898}
- {id: 6, label: HEAD_UPARM, length: 0.12506195952831833, volume: 0.16098790322580644,
  height: 0.8886722980290233}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
