id: syn-3993
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_A, length: 0.16170050840396877, volume: 0.09732142857142857,
  height: 0.6824457593688361}
- {id: 1, label: BODY, length: 0.023149246913819716, volume: 0.033163265306122444,
  height: 0.7745726495726496}
- {id: 2, label: HEAD_UPARM, length: 0.0941208157420147, volume: 0.15573979591836737,
  height: 0.8974358974358974}
- {id: 3, label: LEG_B, length: 0.22414510994872558, volume: 0.15255102040816326,
  height: 0.22542735042735043}
- {id: 4, label: LEG_A, length: 0.2277598678699728, volume: 0.14451530612244898, height: 0.20192307692307693}
- {id: 5, label: BODY_LEGS, length: 0.143311121352492, volume: 0.3200255102040816,
  height: 0.5965099715099714}
- {id: 6, label: ARM_B, length: 0.12581332976900636, volume: 0.09668367346938775,
  height: 0.6518111518111518}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
