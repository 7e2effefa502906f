id: syn-4551
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 195
nodes:
- {id: 0, label: HEAD, length: 0.08843785143069707, volume: 0.13125170191522192, height: 0.4597701149425288}
- {id: 1, label: ARM_A, length: 0.21200139297725165, volume: 0.14150857765271851,
  height: 0.3706896551724138}
- {id: 2, label: BODY, length: 0.01680333117910432, volume: 0.019152219297449397,
  height: 0.6379310344827588}
- {id: 3, label: LOWBODY, length: 0.03131452149335829, volume: 0.0342198420622674,
  height: 0.5850574712643679}
- {id: 4, label: ARM_B, length: 0.19870064986322933, volume: 0.08695652173913043,
  height: 0.2676005747126437}
- {id: 5, label: LEG_A, length: 0.21151740863405463, volume: 0.19406371970590902,
  height: 0.3706896551724138}
- {id: 6, label: BODY_LEGS, length: 0.24122484442230474, volume: 0.3928474176273033,
  height: 0.8679802955665024}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
