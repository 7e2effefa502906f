id: syn-4118
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_B, length: 0.19613347565064024, volume: 0.09547402249598286,
  height: 0.7856569133677569}
- {id: 1, label: LEG_B, length: 0.1997466642032455, volume: 0.1590787359400107, height: 0.21708455443395203}
- {id: 2, label: BODY, length: 0.13407411482337772, volume: 0.348821638993037, height: 0.5902008032128514}
- {id: 3, label: HEAD, length: 0.08253522051761406, volume: 0.10873058382431708, height: 0.8548862115127174}
- {id: 4, label: UNLABELED, length: 0.01344628057067339, volume: 0.009373326191751472,
  height: 0.748326639892905}
- {id: 5, label: LEG_A, length: 0.1972506037825165, volume: 0.1835832886984467, height: 0.24935034254665717}
- {id: 6, label: ARM_A, length: 0.17681364045193265, volume: 0.0949384038564542, height: 0.8483589530535939}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [4, 6]
