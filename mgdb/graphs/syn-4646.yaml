id: syn-4646
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:285
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 285
nodes:
- {id: 0, label: ARM_A, length: 0.16473168781832248, volume: 0.09887173396674583,
  height: 0.8190981432360742}
- {id: 1, label: LEG_A, length: 0.2680757615597751, volume: 0.2699673396674584, height: 0.3097435897435896}
- {id: 2, label: BODY, length: 0.014979617486566385, volume: 0.010243467933491684,
  height: 0.8}
- {id: 3, label: HEAD, length: 0.08119981570856638, volume: 0.12062054631828976, height: 0.9169230769230768}
- {id: 4, label: LOWBODY, length: 0.04924839404250994, volume: 0.11319774346793347,
  height: 0.7153846153846154}
- {id: 5, label: LEG_B, length: 0.2378386151145744, volume: 0.27783551068883605, height: 0.36804733727810646}
- {id: 6, label: ARM_B, length: 0.18392610826968517, volume: 0.10926365795724463,
  height: 0.7748717948717949}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
