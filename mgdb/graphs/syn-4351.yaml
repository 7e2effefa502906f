id: syn-4351
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:420
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 420
nodes:
- {id: 0, label: ARM_B, length: 0.11120685585333484, volume: 0.08607036219654679,
  height: 0.6724960254372018}
- {id: 1, label: BODY, length: 0.03028478543433654, volume: 0.03868622614565753, height: 0.7702702702702702}
- {id: 2, label: LOWBODY, length: 0.08127648211843842, volume: 0.170453070232377,
  height: 0.6547619047619047}
- {id: 3, label: LEG_B, length: 0.2709725468052011, volume: 0.2344541087887836, height: 0.2648443898443898}
- {id: 4, label: HEAD_UPARM, length: 0.08904041712890474, volume: 0.14773464883811502,
  height: 0.8986486486486487}
- {id: 5, label: ARM_A, length: 0.15116347347003334, volume: 0.10554329482019992,
  height: 0.6779279279279279}
- {id: 6, label: LEG_A, length: 0.2660554391897508, volume: 0.21705828897832014, height: 0.27163209721349246}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
