id: syn-4285
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.16717535855268287, volume: 0.10619469026548674,
  height: 0.7143589743589743}
- {id: 1, label: LEG_B, length: 0.2244068134087891, volume: 0.16776232616940584, height: 0.25307936507936507}
- {id: 2, label: HEAD, length: 0.07863051054154709, volume: 0.1208596713021492, height: 0.918974358974359}
- {id: 3, label: BODY_LEGS, length: 0.15971248868623972, volume: 0.3580278128950696,
  height: 0.6468376068376068}
- {id: 4, label: UNLABELED, length: 0.026651990242352014, volume: 0.009228824273072062,
  height: 0.01333333333333333}
- {id: 5, label: LEG_A, length: 0.19952767141569847, volume: 0.14260429835651076,
  height: 0.2341975308641975}
- {id: 6, label: ARM_A, length: 0.14389516715269077, volume: 0.09532237673830596,
  height: 0.752463768115942}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
