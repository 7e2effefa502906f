id: syn-3365
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_on_body~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
  seed: 1
  index: 2
  pose: arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.030226325342945223, volume: 0.0024614276280242537,
  height: 0.7657894736842105}
- {id: 1, label: UNLABELED, length: 0.0712636817591098, volume: 0.008284805187008464,
  height: 0.7214912280701754}
- {id: 2, label: UNLABELED, length: 0.026878975751850574, volume: 0.0024013928078285406,
  height: 0.8026315789473683}
- {id: 3, label: UNLABELED, length: 0.015839828335754837, volume: 0.0028816713693942484,
  height: 0.8026315789473684}
- {id: 4, label: ARM_A, length: 0.08209025858411616, volume: 0.08969202137239599,
  height: 0.8451417004048583}
- {id: 5, label: LEG_B, length: 0.28933259665131006, volume: 0.2550879510115867, height: 0.26397011046133845}
- {id: 6, label: BODY_ARM, length: 0.09481778945895704, volume: 0.18868943987512754,
  height: 0.7165570175438596}
- {id: 7, label: LEG_A, length: 0.28761985007993546, volume: 0.2275319685417542, height: 0.2943967060508414}
- {id: 8, label: HEAD_UPARMS_BODY, length: 0.10193069403602077, volume: 0.22296932220687996,
  height: 0.9029605263157895}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 6]
- [4, 8]
- [5, 6]
- [5, 7]
- [6, 7]
- [6, 8]
