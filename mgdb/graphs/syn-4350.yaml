id: syn-4350
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 120
nodes:
- {id: 0, label: UNLABELED, length: 0.03660482565449514, volume: 0.001032258064516129,
  height: 0.9875156054931337}
- {id: 1, label: ARM_B, length: 0.19288323566028087, volume: 0.10993548387096773,
  height: 0.8158941947565542}
- {id: 2, label: LEG_B, length: 0.17696366780492293, volume: 0.13806451612903226,
  height: 0.18539325842696633}
- {id: 3, label: BODY_LEGS, length: 0.13802364066253153, volume: 0.3976774193548387,
  height: 0.5168539325842696}
- {id: 4, label: BODY, length: 0.019847677481461372, volume: 0.02825806451612903,
  height: 0.6928838951310862}
- {id: 5, label: HEAD, length: 0.07601527079352499, volume: 0.11806451612903225, height: 0.7918673087212411}
- {id: 6, label: LEG_A, length: 0.19836053530599074, volume: 0.12735483870967743,
  height: 0.16064378985727298}
- {id: 7, label: ARM_A, length: 0.16130114663679243, volume: 0.07961290322580646,
  height: 0.8160781166399143}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
