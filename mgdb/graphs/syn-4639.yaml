id: syn-4639
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 105
nodes:
- {id: 0, label: ARM_A, length: 0.05376819739682829, volume: 0.08584525628559521,
  height: 0.7307960893854748}
- {id: 1, label: BODY_ARM, length: 0.09159012621009766, volume: 0.17564939574940963,
  height: 0.5916480446927375}
- {id: 2, label: LEG_A, length: 0.17300389199882973, volume: 0.15099319349909707,
  height: 0.3749999999999999}
- {id: 3, label: LEG_B, length: 0.11521388444144012, volume: 0.03729684678427559,
  height: 0.10460526315789473}
- {id: 4, label: UNLABELED, length: 0.05190214119694852, volume: 0.009167939991665508,
  height: 0.24999999999999997}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.12978551540193742, volume: 0.22454507570495902,
  height: 0.8749999999999999}
- {id: 6, label: BODY_ARM, length: 0.07727398750716086, volume: 0.12411446034171413,
  height: 0.7045454545454545}
- {id: 7, label: LEG_A, length: 0.12288710127426512, volume: 0.13779691623836646,
  height: 0.4124999999999999}
- {id: 8, label: LEG_B, length: 0.18457515457249224, volume: 0.054590915404917346,
  height: 0.15288461538461537}
edges:
- [0, 1]
- [0, 5]
- [0, 6]
- [1, 2]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [4, 7]
- [4, 8]
- [5, 6]
- [7, 8]
