id: syn-4092
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_A, length: 0.18002098280987788, volume: 0.1003598046774608, height: 0.680365296803653}
- {id: 1, label: BODY, length: 0.08980851155871379, volume: 0.22269339501413518, height: 0.6446414182111202}
- {id: 2, label: HEAD, length: 0.08980851155871382, volume: 0.12117707530197892, height: 0.8896051571313456}
- {id: 3, label: LEG_B, length: 0.2538237585150256, volume: 0.2061166795168337, height: 0.22961513372472273}
- {id: 4, label: UNLABELED, length: 0.012827112487043367, volume: 0.007838601901824723,
  height: 0.5205479452054794}
- {id: 5, label: BODY_ARM, length: 0.1531515897297948, volume: 0.15959907478797225,
  height: 0.68986301369863}
- {id: 6, label: LEG_A, length: 0.2205595333408308, volume: 0.18221536879979439, height: 0.2602739726027397}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
