id: syn-3974
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4140
nodes:
- {id: 0, label: LEG_B, length: 0.23821405546941937, volume: 0.25047984644913623,
  height: 0.2735930735930735}
- {id: 1, label: LEG_A, length: 0.25263723991237436, volume: 0.23992322456813817,
  height: 0.26167449571704876}
- {id: 2, label: BODY, length: 0.09116235370052536, volume: 0.20482588428845624, height: 0.6436688311688311}
- {id: 3, label: ARM_B, length: 0.16441165815937703, volume: 0.09363860707430764,
  height: 0.8594619666048238}
- {id: 4, label: HEAD, length: 0.08992618644458887, volume: 0.12133260213874417, height: 0.8693659281894575}
- {id: 5, label: ARM_A, length: 0.163648506313715, volume: 0.08979983548121744, height: 0.8528138528138527}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
