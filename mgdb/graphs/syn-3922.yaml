id: syn-3922
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2430
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2430
nodes:
- {id: 0, label: LEG_A, length: 0.1850599021159039, volume: 0.10695538057742783, height: 0.17159346846846849}
- {id: 1, label: BODY_LEGS, length: 0.22457691073122918, volume: 0.48123359580052494,
  height: 0.608108108108108}
- {id: 2, label: LEG_B, length: 0.15073393292878084, volume: 0.09671916010498688,
  height: 0.24467649467649472}
- {id: 3, label: BODY, length: 0.03547204919066036, volume: 0.03608923884514436, height: 0.8531531531531531}
- {id: 4, label: ARM_A, length: 0.13827886301922734, volume: 0.06863517060367455,
  height: 0.7635135135135136}
- {id: 5, label: HEAD, length: 0.07215353986823321, volume: 0.10446194225721786, height: 0.9391891891891893}
- {id: 6, label: ARM_B, length: 0.19372480214596519, volume: 0.10590551181102362,
  height: 0.7811144477811145}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
