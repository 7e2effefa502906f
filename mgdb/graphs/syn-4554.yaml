id: syn-4554
topology: BODY+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 15
nodes:
- {id: 0, label: UNLABELED, length: 0.04041588217660295, volume: 0.0032988587731811697,
  height: 0.5353535353535352}
- {id: 1, label: LOWARM_A, length: 0.12214741310289491, volume: 0.0856811697574893,
  height: 0.6078431372549019}
- {id: 2, label: LEG_B, length: 0.22594722510072207, volume: 0.18589514978601998,
  height: 0.28045157456922165}
- {id: 3, label: LEG_A, length: 0.019142893695008472, volume: 0.02121968616262482,
  height: 0.5572390572390573}
- {id: 4, label: HEAD_BODY_UPARMS, length: 0.17213414725610862, volume: 0.3511947218259629,
  height: 0.8181818181818182}
- {id: 5, label: BODY, length: 0.027493581593201005, volume: 0.039140513552068476,
  height: 0.6060606060606061}
- {id: 6, label: LEG_A, length: 0.26866083942751134, volume: 0.19712910128388017,
  height: 0.24605024605024609}
- {id: 7, label: BODY_ARM, length: 0.12405801764795062, volume: 0.11644079885877319,
  height: 0.67003367003367}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
