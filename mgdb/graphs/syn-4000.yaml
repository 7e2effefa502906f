id: syn-4000
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 270
nodes:
- {id: 0, label: ARM_A, length: 0.15240232891614838, volume: 0.06688353936239429,
  height: 0.7088963963963963}
- {id: 1, label: HEAD_UPARM, length: 0.08811765525249142, volume: 0.13428757319453483,
  height: 0.9272349272349272}
- {id: 2, label: BODY, length: 0.02655889103414519, volume: 0.02134027325959662, height: 0.8367117117117117}
- {id: 3, label: LEG_A, length: 0.1728883310964567, volume: 0.10982433311646064, height: 0.20893970893970892}
- {id: 4, label: LEG_B, length: 0.17276833148443482, volume: 0.09147690305790501,
  height: 0.17660764212488347}
- {id: 5, label: BODY_LEGS, length: 0.2068063073265507, volume: 0.4674040338321406,
  height: 0.5881028086910439}
- {id: 6, label: ARM_B, length: 0.18045815488977274, volume: 0.10878334417696812,
  height: 0.8537768537768536}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
