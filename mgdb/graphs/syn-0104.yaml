id: syn-0104
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1928209803109273, volume: 0.1000614817091915, height: 0.8275862068965518}
- {id: 1, label: HEAD, length: 0.08793604000575042, volume: 0.1168152474638795, height: 0.9149159663865545}
- {id: 2, label: BODY_LEGS, length: 0.18833528085418075, volume: 0.5138333845680909,
  height: 0.5740037950664136}
- {id: 3, label: ARM_A, length: 0.1652882830766243, volume: 0.09406701506301875, height: 0.724313725490196}
- {id: 4, label: LEG_B, length: 0.17139068992760775, volume: 0.0920688595142945, height: 0.1688453159041394}
- {id: 5, label: LEG_A, length: 0.15169759646310693, volume: 0.08023363049492777,
  height: 0.17647058823529416}
- {id: 6, label: UNLABELED, length: 0.04253112936180274, volume: 0.0029203811865969875,
  height: 0.531045751633987}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [4, 5]
