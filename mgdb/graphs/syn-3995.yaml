id: syn-3995
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 300
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.10119664916511079, volume: 0.16100481582715084,
  height: 0.9024691358024692}
- {id: 1, label: BODY_ARM, length: 0.12580335268759135, volume: 0.2803592346739555,
  height: 0.6741255144032922}
- {id: 2, label: LEG_A, length: 0.30541857864671756, volume: 0.2512039567877131, height: 0.2655038759689922}
- {id: 3, label: ARM_A, length: 0.18510467343775272, volume: 0.09644670050761421,
  height: 0.8041465378421901}
- {id: 4, label: LEG_B, length: 0.28247674606282763, volume: 0.21098529220356632,
  height: 0.2648578811369509}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
