id: syn-4011
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_B, length: 0.22955292507092676, volume: 0.18987029030265595,
  height: 0.3033205619412516}
- {id: 1, label: LEG_A, length: 0.24766895540808345, volume: 0.20123533045089562,
  height: 0.2928009679370841}
- {id: 2, label: LOWBODY, length: 0.10136984849553216, volume: 0.25818406423718343,
  height: 0.7199233716475096}
- {id: 3, label: ARM_B, length: 0.1346353009590401, volume: 0.09894996911673873, height: 0.6821589205397303}
- {id: 4, label: BODY, length: 0.015689247672008702, volume: 0.011365040148239653,
  height: 0.82183908045977}
- {id: 5, label: HEAD, length: 0.09655903840237469, volume: 0.139715873996294, height: 0.9094827586206898}
- {id: 6, label: ARM_A, length: 0.17452468399203414, volume: 0.1006794317479926, height: 0.703580901856764}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
