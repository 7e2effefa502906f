id: syn-3364
topology: ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 1
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03870163631162927, volume: 0.0030382461575122126,
  height: 0.4875}
- {id: 1, label: ARM_A, length: 0.12276874881681592, volume: 0.09638984868342666,
  height: 0.606712962962963}
- {id: 2, label: UNLABELED, length: 0.02887678532772716, volume: 0.0011318956273084714,
  height: 0.5}
- {id: 3, label: LEG_B, length: 0.2744741968159743, volume: 0.20844751578696533, height: 0.28750000000000003}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.19822117280380175, volume: 0.4406648397474086,
  height: 0.8061197916666667}
- {id: 5, label: UNLABELED, length: 0.01899352745115403, volume: 0.006553079947575361,
  height: 0.5902777777777778}
- {id: 6, label: LEG_A, length: 0.31796393247289756, volume: 0.24377457404980343,
  height: 0.27211538461538454}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
