id: syn-3862
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 630
nodes:
- {id: 0, label: BODY_LEGS, length: 0.13306179414664873, volume: 0.3556191467221644,
  height: 0.721078431372549}
- {id: 1, label: LEG_A, length: 0.223933858041137, volume: 0.17156607700312176, height: 0.27404295051353866}
- {id: 2, label: LEG_B, length: 0.20626408393977175, volume: 0.16285119667013528,
  height: 0.3770184544405997}
- {id: 3, label: ARM_B, length: 0.17434968575774604, volume: 0.10783038501560874,
  height: 0.7605042016806723}
- {id: 4, label: ARM_A, length: 0.17576345885578146, volume: 0.09092091571279916,
  height: 0.7421218487394956}
- {id: 5, label: HEAD, length: 0.08662711925891489, volume: 0.11121227887617066, height: 0.917016806722689}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
