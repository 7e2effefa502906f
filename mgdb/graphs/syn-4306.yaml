id: syn-4306
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:270
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 270
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09859054539601138, volume: 0.17471294363256784,
  height: 0.9019189765458421}
- {id: 1, label: ARM_B, length: 0.18372690295368943, volume: 0.12343423799582463,
  height: 0.7014925373134328}
- {id: 2, label: ARM_A, length: 0.11486426100165593, volume: 0.07515657620041755,
  height: 0.716417910447761}
- {id: 3, label: BODY, length: 0.10168892505786499, volume: 0.23812630480167016, height: 0.6726368159203979}
- {id: 4, label: LEG_B, length: 0.247972934293455, volume: 0.19258872651356995, height: 0.2704768838733163}
- {id: 5, label: LEG_A, length: 0.25315643129732324, volume: 0.1959812108559499, height: 0.2647476901208244}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
