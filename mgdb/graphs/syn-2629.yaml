id: syn-2629
topology: ARM_C+BODY_ARM+HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_crossed~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
  seed: 1
  index: 1
  pose: arms_crossed
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.06763587015927053, volume: 0.07530026109660573,
  height: 0.7666666666666667}
- {id: 1, label: BODY_ARM, length: 0.09445433028012035, volume: 0.16804177545691903,
  height: 0.6666666666666667}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.1472062799184376, volume: 0.27592689295039163,
  height: 0.875}
- {id: 3, label: LEG_B, length: 0.34522944314079707, volume: 0.24375979112271542,
  height: 0.2868814192343604}
- {id: 4, label: LEG_A, length: 0.3454740765013745, volume: 0.23697127937336812, height: 0.28113553113553114}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
