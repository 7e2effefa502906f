id: syn-3986
topology: ARM+BODY+BODY_ARM+HEAD_BODY_UPARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4500
nodes:
- {id: 0, label: LOWARM_A, length: 0.06696558967457136, volume: 0.051595214356929216,
  height: 0.5414414414414415}
- {id: 1, label: LEG_B, length: 0.24528393429909007, volume: 0.16400797607178463,
  height: 0.2840272705137571}
- {id: 2, label: BODY, length: 0.02786889826255004, volume: 0.032028913260219345,
  height: 0.5596846846846847}
- {id: 3, label: BODY_ARM, length: 0.06756924728750403, volume: 0.1178963110667996,
  height: 0.6486486486486487}
- {id: 4, label: LEG_A, length: 0.30258455794493877, volume: 0.23678963110667994,
  height: 0.27275234418091565}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.14209346182573335, volume: 0.2903788634097707,
  height: 0.8581081081081082}
- {id: 6, label: ARM_A, length: 0.14763431070561236, volume: 0.10730309072781655,
  height: 0.6363636363636362}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
