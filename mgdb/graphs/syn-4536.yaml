id: syn-4536
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 195
nodes:
- {id: 0, label: UNLABELED, length: 0.045325748567331896, volume: 0.0036810917579457713,
  height: 0.8640552995391705}
- {id: 1, label: ARM_B, length: 0.16235870866870658, volume: 0.08888489854551984,
  height: 0.8835125448028671}
- {id: 2, label: HEAD, length: 0.08214149695419944, volume: 0.12372059615729934, height: 0.8951612903225805}
- {id: 3, label: BODY, length: 0.012692112283756597, volume: 0.010684144370623093,
  height: 0.7741935483870968}
- {id: 4, label: LOWBODY, length: 0.08190973524407573, volume: 0.18602980786496678,
  height: 0.6451612903225806}
- {id: 5, label: ARM_A, length: 0.17596207361541744, volume: 0.1147423235769438, height: 0.7096774193548387}
- {id: 6, label: LEG_B, length: 0.22922011132416717, volume: 0.24331118692763512,
  height: 0.3321708805579771}
- {id: 7, label: LEG_A, length: 0.21039001334234514, volume: 0.22894595079906627,
  height: 0.25134408602150543}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
