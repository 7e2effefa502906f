id: syn-4562
topology: ARM+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.12676722214033806, volume: 0.08734155235283904,
  height: 0.2867647058823529}
- {id: 1, label: BODY_LEGS, length: 0.23224660684423606, volume: 0.06355270012154887,
  height: 0.06684491978609626}
- {id: 2, label: ARM_A, length: 0.15951034213847942, volume: 0.08855704115297794,
  height: 0.7444586530264278}
- {id: 3, label: UNLABELED, length: 0.06473679899275867, volume: 0.005209237714881056,
  height: 0.15294117647058825}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.13373843609217934, volume: 0.2602882444868901,
  height: 0.8744553376906319}
- {id: 5, label: BODY_LEGS, length: 0.16053859389963612, volume: 0.40206633096023614,
  height: 0.5737425404944588}
- {id: 6, label: LEG_A, length: 0.12246199989237244, volume: 0.09298489321062683,
  height: 0.2941176470588236}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [0, 6]
- [1, 3]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
- [5, 6]
