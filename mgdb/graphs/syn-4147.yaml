id: syn-4147
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:450
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 450
nodes:
- {id: 0, label: ARM_B, length: 0.17754377678488226, volume: 0.09571093642256241,
  height: 0.7321981424148607}
- {id: 1, label: BODY, length: 0.08004377537154157, volume: 0.2130740587505172, height: 0.5995065789473684}
- {id: 2, label: HEAD, length: 0.09134049827280714, volume: 0.12770652323817405, height: 0.8215460526315788}
- {id: 3, label: LEG_B, length: 0.2352977100640129, volume: 0.24093228520204113, height: 0.2324561403508771}
- {id: 4, label: ARM_A, length: 0.19208741801185875, volume: 0.09460764032547235,
  height: 0.8633276740237691}
- {id: 5, label: LEG_A, length: 0.22368682149489744, volume: 0.22796855606123295,
  height: 0.2651821862348177}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
