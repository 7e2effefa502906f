id: syn-4042
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1530
nodes:
- {id: 0, label: ARM_B, length: 0.18606188217564132, volume: 0.10611947547353083,
  height: 0.8096245372818613}
- {id: 1, label: LEG_B, length: 0.21520759163941452, volume: 0.16670713938805246,
  height: 0.22373145979703357}
- {id: 2, label: BODY_LEGS, length: 0.13433881691275054, volume: 0.3711753278290432,
  height: 0.48816029143897993}
- {id: 3, label: BODY, length: 0.01909628263122282, volume: 0.01408450704225352, height: 0.6967213114754098}
- {id: 4, label: HEAD, length: 0.08902065473340476, volume: 0.10514813016027197, height: 0.8442622950819673}
- {id: 5, label: LEG_A, length: 0.2119249907218712, volume: 0.16525012141816414, height: 0.1974802671523983}
- {id: 6, label: ARM_A, length: 0.1443497811856947, volume: 0.07151529868868382, height: 0.7118537200504413}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
