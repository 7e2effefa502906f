id: syn-0909
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-0
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23010067469277862, volume: 0.18631017852610204,
  height: 0.24068376068376074}
- {id: 1, label: BODY_LEGS, length: 0.12101051184745235, volume: 0.29672561130383285,
  height: 0.6336363636363634}
- {id: 2, label: ARM_B, length: 0.19881026163242643, volume: 0.10186987054742365,
  height: 0.7317241379310344}
- {id: 3, label: HEAD_UPARM, length: 0.10550078237312407, volume: 0.14087486250951858,
  height: 0.892941176470588}
- {id: 4, label: LEG_A, length: 0.21288968704427874, volume: 0.17962602589051527,
  height: 0.25333333333333335}
- {id: 5, label: ARM_A, length: 0.1316880824099399, volume: 0.09459345122260768, height: 0.755238095238095}
edges:
- [0, 1]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 5]
