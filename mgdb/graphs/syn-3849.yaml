id: syn-3849
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 330
nodes:
- {id: 0, label: LEG_A, length: 0.2738182759094666, volume: 0.2709039165198536, height: 0.30535211267605633}
- {id: 1, label: LEG_B, length: 0.233114769730094, volume: 0.24447757148665128, height: 0.3932542624166049}
- {id: 2, label: LOWBODY, length: 0.0723289783997003, volume: 0.16519853638704432,
  height: 0.7253521126760564}
- {id: 3, label: BODY, length: 0.028227321319458116, volume: 0.027239463341916247,
  height: 0.831924882629108}
- {id: 4, label: ARM_A, length: 0.1479443515797533, volume: 0.07900799566336901, height: 0.7448458869156972}
- {id: 5, label: ARM_B, length: 0.17239198447015736, volume: 0.1038081040791435, height: 0.7530181086519115}
- {id: 6, label: HEAD, length: 0.0721743185913701, volume: 0.10936441252202193, height: 0.9389671361502347}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
