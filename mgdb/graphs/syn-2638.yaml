id: syn-2638
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: head_on_shoulder_l~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: head_on_shoulder
  seed: 1
  index: 1
  pose: head_on_shoulder_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.20247872782448945, volume: 0.11763470223715995,
  height: 0.8208253968253968}
- {id: 1, label: BODY, length: 0.08875227004762117, volume: 0.2105871232013444, height: 0.753827160493827}
- {id: 2, label: LEG_B, length: 0.2605130948005931, volume: 0.25280957882575356, height: 0.29710691823899354}
- {id: 3, label: HEAD_UPARM, length: 0.19773577940946813, volume: 0.18411931519798339,
  height: 0.9554320987654319}
- {id: 4, label: LEG_A, length: 0.25052012791782813, volume: 0.23484928053775866,
  height: 0.3138666666666666}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
