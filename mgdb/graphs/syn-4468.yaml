id: syn-4468
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_39:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_39.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.1406201176766155, volume: 0.07703833187663878, height: 0.6923076923076923}
- {id: 1, label: HEAD_UPARM, length: 0.0926773157001044, volume: 0.14670995130478212,
  height: 0.9102564102564104}
- {id: 2, label: BODY, length: 0.023801213276347523, volume: 0.013359970033712072,
  height: 0.8034188034188033}
- {id: 3, label: BODY_LEGS, length: 0.23662474400911118, volume: 0.4868273192658259,
  height: 0.5579297245963912}
- {id: 4, label: LEG_B, length: 0.1876649067450374, volume: 0.08727681358471717, height: 0.1464019851116625}
- {id: 5, label: ARM_A, length: 0.13620313111436344, volume: 0.11037582719440628,
  height: 0.7024827024827026}
- {id: 6, label: LEG_A, length: 0.1824085714784206, volume: 0.07841178673991758, height: 0.1517094017094017}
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
