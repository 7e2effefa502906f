id: syn-4303
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 180
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.09517949451976167, volume: 0.1602209944751381,
  height: 0.9155505952380951}
- {id: 1, label: ARM_B, length: 0.17166165831928934, volume: 0.11141804788213627,
  height: 0.7278645833333331}
- {id: 2, label: ARM_A, length: 0.1270892498268359, volume: 0.08997632202052092, height: 0.7366071428571428}
- {id: 3, label: BODY, length: 0.01733969158908828, volume: 0.015127598000526177,
  height: 0.8038194444444443}
- {id: 4, label: LOWBODY, length: 0.0806402772622283, volume: 0.1998158379373849,
  height: 0.703125}
- {id: 5, label: LEG_B, length: 0.2543949807467892, volume: 0.20731386477242833, height: 0.2905505952380952}
- {id: 6, label: LEG_A, length: 0.2536946477360073, volume: 0.2161273349118653, height: 0.30585937499999993}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
