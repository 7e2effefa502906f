id: syn-4113
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 720
nodes:
- {id: 0, label: ARM_B, length: 0.20150495295812057, volume: 0.10135827780625321,
  height: 0.7415865384615383}
- {id: 1, label: LEG_A, length: 0.18055886467277119, volume: 0.11583803177857512,
  height: 0.1987179487179487}
- {id: 2, label: BODY_LEGS, length: 0.18713461827149114, volume: 0.46501793951819587,
  height: 0.5901320901320901}
- {id: 3, label: HEAD, length: 0.08338414340475964, volume: 0.10366478728856998, height: 0.9094017094017094}
- {id: 4, label: ARM_A, length: 0.17051770983392509, volume: 0.09033828805740647,
  height: 0.799679487179487}
- {id: 5, label: LEG_B, length: 0.17689971085893252, volume: 0.1237826755509995, height: 0.1923076923076923}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
