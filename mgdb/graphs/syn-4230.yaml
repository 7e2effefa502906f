id: syn-4230
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_B, length: 0.16456227215102442, volume: 0.08935678520991142,
  height: 0.6443859649122808}
- {id: 1, label: HEAD, length: 0.0952591619842767, volume: 0.1306971369880601, height: 0.9007675438596491}
- {id: 2, label: LEG_B, length: 0.25031336671089977, volume: 0.22929772756451408,
  height: 0.2766081871345029}
- {id: 3, label: BODY, length: 0.02319561680443669, volume: 0.020926948260367187,
  height: 0.7708333333333333}
- {id: 4, label: LOWBODY, length: 0.0858295293416247, volume: 0.16407754525613047,
  height: 0.6578947368421053}
- {id: 5, label: LEG_A, length: 0.23767481951380875, volume: 0.23173706509179615,
  height: 0.33102493074792244}
- {id: 6, label: ARM_A, length: 0.14316523349392893, volume: 0.1339067916292207, height: 0.6304347826086956}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
