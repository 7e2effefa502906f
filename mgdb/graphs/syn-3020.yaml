id: syn-3020
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.19734167808471026, volume: 0.12412769116555308,
  height: 0.8071428571428572}
- {id: 1, label: LEG_B, length: 0.2396095200155251, volume: 0.2329621380846325, height: 0.2858771929824561}
- {id: 2, label: BODY, length: 0.09322631213037022, volume: 0.19443207126948772, height: 0.729775828460039}
- {id: 3, label: HEAD_UPARM, length: 0.221619984815765, volume: 0.2054194506310319,
  height: 0.9411184210526317}
- {id: 4, label: LEG_A, length: 0.24820250495362942, volume: 0.2430586488492947, height: 0.3090350877192982}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
