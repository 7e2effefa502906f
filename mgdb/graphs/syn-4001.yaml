id: syn-4001
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 300
nodes:
- {id: 0, label: LOWARM_A, length: 0.09358782162795101, volume: 0.07569669475048607,
  height: 0.6254826254826255}
- {id: 1, label: LEG_A, length: 0.23738678518896505, volume: 0.1406351263771873, height: 0.2177606177606178}
- {id: 2, label: HEAD_UPARM, length: 0.09978957949519471, volume: 0.18418664938431625,
  height: 0.9054054054054054}
- {id: 3, label: BODY_LEGS, length: 0.11323446397557285, volume: 0.2478289047310434,
  height: 0.5608108108108107}
- {id: 4, label: BODY, length: 0.06061020991852066, volume: 0.10511989630589759, height: 0.7432432432432432}
- {id: 5, label: LEG_B, length: 0.20669448341101704, volume: 0.12987686325340245,
  height: 0.222972972972973}
- {id: 6, label: ARM_A, length: 0.18869665638277872, volume: 0.11665586519766688,
  height: 0.8481081081081082}
edges:
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 6]
