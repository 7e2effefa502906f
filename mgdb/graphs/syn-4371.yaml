id: syn-4371
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1020
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1020
nodes:
- {id: 0, label: ARM_A, length: 0.13586279470522572, volume: 0.09957570936091222,
  height: 0.6816666666666666}
- {id: 1, label: HEAD, length: 0.08119055279171301, volume: 0.1222487403871652, height: 0.9}
- {id: 2, label: BODY, length: 0.07587472252850178, volume: 0.18774860779634048, height: 0.68}
- {id: 3, label: UNLABELED, length: 0.014022192759901419, volume: 0.005701405462741978,
  height: 0.7866666666666666}
- {id: 4, label: ARM_B, length: 0.1749042790847467, volume: 0.09347653142402546, height: 0.737283950617284}
- {id: 5, label: LEG_A, length: 0.25870555029637804, volume: 0.25019888623707237,
  height: 0.3066666666666667}
- {id: 6, label: LEG_B, length: 0.2594399078335334, volume: 0.24105011933174222, height: 0.2758333333333333}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [5, 6]
