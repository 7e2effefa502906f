id: syn-4052
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2010
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2010
nodes:
- {id: 0, label: UNLABELED, length: 0.027603256666675936, volume: 0.0017150395778364115,
  height: 0.9815384615384615}
- {id: 1, label: UNLABELED, length: 0.013801628333337958, volume: 0.0015831134564643799,
  height: 0.9538461538461538}
- {id: 2, label: ARM_B, length: 0.15683448088660554, volume: 0.09749340369393139,
  height: 0.7917948717948716}
- {id: 3, label: UNLABELED, length: 0.019582547456277917, volume: 0.001187335092348285,
  height: 0.9615384615384615}
- {id: 4, label: LOWBODY, length: 0.06493641898360751, volume: 0.16952506596306066,
  height: 0.6153846153846153}
- {id: 5, label: HEAD, length: 0.08055506615780235, volume: 0.13245382585751977, height: 0.8194871794871795}
- {id: 6, label: BODY, length: 0.0151958759275937, volume: 0.014379947229551451, height: 0.7230769230769231}
- {id: 7, label: LEG_B, length: 0.23879870839343095, volume: 0.25224274406332453,
  height: 0.2586080586080586}
- {id: 8, label: ARM_A, length: 0.14154249861409418, volume: 0.08377308707124011,
  height: 0.8294871794871795}
- {id: 9, label: LEG_A, length: 0.24114951858057396, volume: 0.24564643799472294,
  height: 0.2667832167832167}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 6]
- [4, 7]
- [4, 9]
- [5, 6]
- [5, 8]
- [6, 8]
- [7, 9]
