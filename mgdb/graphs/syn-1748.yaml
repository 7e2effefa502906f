id: syn-1748
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1816302783559388, volume: 0.11411573823688478, height: 0.6934277843368751}
- {id: 1, label: LEG_B, length: 0.24246164468033637, volume: 0.24589868397331888,
  height: 0.2924901185770751}
- {id: 2, label: BODY, length: 0.06131831374086324, volume: 0.1319632233639805, height: 0.6883116883116883}
- {id: 3, label: HEAD_UPARM, length: 0.09989808294449032, volume: 0.18190012619433926,
  height: 0.8831168831168832}
- {id: 4, label: UNLABELED, length: 0.011716070531290645, volume: 0.0035154137371552186,
  height: 0.5974025974025974}
- {id: 5, label: LEG_A, length: 0.244177423485214, volume: 0.23084550207319268, height: 0.2922077922077922}
- {id: 6, label: ARM_A, length: 0.10648089985641462, volume: 0.08824589868397331,
  height: 0.6288448393711551}
- {id: 7, label: UNLABELED, length: 0.015858326992058393, volume: 0.001352082206598161,
  height: 0.5259740259740259}
- {id: 8, label: UNLABELED, length: 0.013789852511281066, volume: 0.0012619433928249503,
  height: 0.531024531024531}
- {id: 9, label: UNLABELED, length: 0.02266910690211256, volume: 0.0009013881377321074,
  height: 0.5075757575757575}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
