id: syn-3841
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2730
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2730
nodes:
- {id: 0, label: LEG_B, length: 0.1826966665933447, volume: 0.08587293388429754, height: 0.15028490028490024}
- {id: 1, label: BODY_LEGS, length: 0.20573084816248288, volume: 0.4615185950413224,
  height: 0.5639804639804639}
- {id: 2, label: ARM_B, length: 0.15337746274138417, volume: 0.10563016528925621,
  height: 0.712931995540691}
- {id: 3, label: LEG_A, length: 0.19619507550534523, volume: 0.10769628099173555,
  height: 0.1467236467236467}
- {id: 4, label: UNLABELED, length: 0.015854032101582788, volume: 0.007747933884297522,
  height: 0.7948717948717948}
- {id: 5, label: HEAD, length: 0.0991747820694738, volume: 0.14656508264462811, height: 0.9038461538461537}
- {id: 6, label: ARM_A, length: 0.14697113282638655, volume: 0.08496900826446281,
  height: 0.7324414715719062}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
