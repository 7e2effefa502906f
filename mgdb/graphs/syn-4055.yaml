id: syn-4055
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2100
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2100
nodes:
- {id: 0, label: ARM_B, length: 0.16936487266673647, volume: 0.08816347513173113,
  height: 0.7864010989010988}
- {id: 1, label: LEG_B, length: 0.24103356991101044, volume: 0.2560082251638607, height: 0.20604395604395606}
- {id: 2, label: BODY, length: 0.061508125183252625, volume: 0.13610075825729342,
  height: 0.530448717948718}
- {id: 3, label: HEAD, length: 0.08581435249395775, volume: 0.11746562138542603, height: 0.816105769230769}
- {id: 4, label: LOWBODY, length: 0.03560934076515074, volume: 0.0686287109626012,
  height: 0.4399038461538462}
- {id: 5, label: UNLABELED, length: 0.010553125889161935, volume: 0.008996272972625625,
  height: 0.4038461538461538}
- {id: 6, label: LEG_A, length: 0.24019100036889737, volume: 0.23210384269374115,
  height: 0.23122710622710624}
- {id: 7, label: ARM_A, length: 0.15592561272183258, volume: 0.09253309343272073,
  height: 0.799071618037135}
edges:
- [0, 2]
- [0, 3]
- [0, 7]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 7]
- [4, 5]
- [5, 6]
