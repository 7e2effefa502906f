id: syn-4093
topology: BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 330
nodes:
- {id: 0, label: BODY_ARM, length: 0.11340074862297932, volume: 0.24323989084594394,
  height: 0.6567284448025786}
- {id: 1, label: LEG_B, length: 0.31094789693301256, volume: 0.23790622674274373,
  height: 0.24931506849315052}
- {id: 2, label: HEAD_UPARM, length: 0.11160245393661744, volume: 0.16447531629868517,
  height: 0.8835616438356165}
- {id: 3, label: BODY_ARM, length: 0.183873144716785, volume: 0.16087819399652692,
  height: 0.6860273972602738}
- {id: 4, label: LEG_A, length: 0.28017575579060566, volume: 0.19350037211610022,
  height: 0.25958904109589037}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
