id: syn-0416
topology: ARM*2+BODY+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10499690132059322, volume: 0.08907415533128565,
  height: 0.7162162162162165}
- {id: 1, label: LEG_B, length: 0.30046556733016244, volume: 0.24868363317244407,
  height: 0.2728579643473259}
- {id: 2, label: BODY, length: 0.07109595674142093, volume: 0.11222027204914438, height: 0.6632016632016633}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11071346470422082, volume: 0.2208205353225099,
  height: 0.8843843843843843}
- {id: 4, label: LEG_A, length: 0.30472168143674266, volume: 0.23530057042562527,
  height: 0.27257044278320863}
- {id: 5, label: ARM_A, length: 0.10800642846685987, volume: 0.09390083369899078,
  height: 0.7162162162162162}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
