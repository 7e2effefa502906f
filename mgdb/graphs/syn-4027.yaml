id: syn-4027
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1080
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1080
nodes:
- {id: 0, label: ARM_B, length: 0.19564995376151947, volume: 0.06040356394129979,
  height: 0.8660850297742693}
- {id: 1, label: BODY, length: 0.04498876985015587, volume: 0.07049266247379454, height: 0.7601835915088927}
- {id: 2, label: HEAD, length: 0.046826471243432144, volume: 0.09198113207547169,
  height: 0.8427997705106138}
- {id: 3, label: LEG_B, length: 0.2173829601670273, volume: 0.14386792452830188, height: 0.19513953248893007}
- {id: 4, label: BODY_LEGS, length: 0.14919496865430848, volume: 0.3582285115303983,
  height: 0.5781526104417671}
- {id: 5, label: ARM_A, length: 0.17766309399797084, volume: 0.10390461215932913,
  height: 0.6742971887550202}
- {id: 6, label: LEG_A, length: 0.16829378232558587, volume: 0.1711215932914046, height: 0.31791164658634535}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
