id: syn-4503
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 375
nodes:
- {id: 0, label: LEG_A, length: 0.2600716949391857, volume: 0.21210019935858543, height: 0.24336717982312475}
- {id: 1, label: ARM_A, length: 0.18308366054380218, volume: 0.11623472306492155,
  height: 0.6589924160346697}
- {id: 2, label: BODY, length: 0.10320647730409484, volume: 0.2306492155673052, height: 0.648301574150787}
- {id: 3, label: HEAD, length: 0.1021662331404565, volume: 0.13989772037791454, height: 0.8869096934548467}
- {id: 4, label: LEG_B, length: 0.17585539721261498, volume: 0.20403917829591747,
  height: 0.3661971830985915}
- {id: 5, label: ARM_B, length: 0.17561653685984585, volume: 0.0970789633353558, height: 0.7968179447052687}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
