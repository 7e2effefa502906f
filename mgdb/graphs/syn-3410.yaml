id: syn-3410
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.019846944747805094, volume: 0.0004243710215216732,
  height: 0.8238396624472575}
- {id: 1, label: ARM_B, length: 0.16165765703339996, volume: 0.10330403152470445,
  height: 0.8524447753785058}
- {id: 2, label: LEG_B, length: 0.20605975939967794, volume: 0.24104274022431038,
  height: 0.28563566318106776}
- {id: 3, label: BODY, length: 0.06966919117356127, volume: 0.17605334949984844, height: 0.6716306775874908}
- {id: 4, label: HEAD, length: 0.1339607665790425, volume: 0.13834495301606548, height: 0.9273172723560639}
- {id: 5, label: LEG_A, length: 0.2219914102183343, volume: 0.2406183692027887, height: 0.25688756515264327}
- {id: 6, label: ARM_A, length: 0.16696732610037388, volume: 0.09978781448923917,
  height: 0.8517001737403822}
- {id: 7, label: UNLABELED, length: 0.019846944747805087, volume: 0.0004243710215216732,
  height: 0.8238396624472575}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
