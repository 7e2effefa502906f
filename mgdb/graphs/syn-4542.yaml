id: syn-4542
topology: ARM*2+BODY_LEGS+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 915
nodes:
- {id: 0, label: ARM_A, length: 0.12728761083228812, volume: 0.10343372985742008,
  height: 0.8936567164179104}
- {id: 1, label: HEAD, length: 0.12601616339594818, volume: 0.11111111111111112, height: 0.943833464257659}
- {id: 2, label: UNLABELED, length: 0.04752766636733266, volume: 0.009449084619927444,
  height: 0.9545131485429994}
- {id: 3, label: LEG_B, length: 0.14894023628369765, volume: 0.08377625917489244,
  height: 0.13791044776119402}
- {id: 4, label: BODY_LEGS, length: 0.20714028861519337, volume: 0.4846874209060998,
  height: 0.5748341625207297}
- {id: 5, label: LEG_A, length: 0.14570330140849602, volume: 0.08394499282881972,
  height: 0.14614427860696516}
- {id: 6, label: LOWARM_A, length: 0.046942968886360625, volume: 0.011726988947945669,
  height: 0.9452736318407959}
- {id: 7, label: ARM_B, length: 0.1504417642106834, volume: 0.11187041255378385, height: 0.8850538971807628}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 7]
- [1, 2]
- [1, 4]
- [1, 7]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [6, 7]
