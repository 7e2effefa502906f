id: syn-4588
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:465
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 465
nodes:
- {id: 0, label: LOWARM_A, length: 0.09097992411255137, volume: 0.06846280282998643,
  height: 0.5557491289198606}
- {id: 1, label: LEG_B, length: 0.26369061942233857, volume: 0.1873079396841278, height: 0.27028372324539574}
- {id: 2, label: BODY_ARM, length: 0.08463653305610677, volume: 0.18387765311227044,
  height: 0.6760670731707317}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.11249181027912895, volume: 0.19666976345315515,
  height: 0.8841463414634146}
- {id: 4, label: LEG_A, length: 0.2820859997721705, volume: 0.24533695419138143, height: 0.27532833020637903}
- {id: 5, label: ARM_A, length: 0.16611511335770388, volume: 0.11834488672907884,
  height: 0.6856368563685639}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
