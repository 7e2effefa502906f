id: syn-4556
topology: ARM+BODY+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_A, length: 0.153717407472768, volume: 0.1040584558499868, height: 0.5540194572452637}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.18037001194310787, volume: 0.32819790474513605,
  height: 0.830156402737048}
- {id: 2, label: BODY, length: 0.02059447229070604, volume: 0.018575578836165157,
  height: 0.6272401433691757}
- {id: 3, label: LEG_B, length: 0.2603953699316243, volume: 0.19728849370543183, height: 0.28225806451612895}
- {id: 4, label: LOWBODY, length: 0.020218771575150275, volume: 0.01795932740558148,
  height: 0.5824372759856631}
- {id: 5, label: LEG_A, length: 0.2611080638128309, volume: 0.22748481380403204, height: 0.289426523297491}
- {id: 6, label: BODY_ARM, length: 0.10359590297381262, volume: 0.1064354256536667,
  height: 0.6708909370199693}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
