id: syn-4197
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 570
nodes:
- {id: 0, label: LEG_A, length: 0.1646556527641457, volume: 0.16695437731196056, height: 0.33982456140350875}
- {id: 1, label: BODY_LEGS, length: 0.13969053155499328, volume: 0.34475955610357584,
  height: 0.6182456140350876}
- {id: 2, label: LEG_A, length: 0.11193337944024764, volume: 0.12638717632552404,
  height: 0.3294090489381348}
- {id: 3, label: LEG_B, length: 0.11951492198095906, volume: 0.052404438964241684,
  height: 0.08521303258145364}
- {id: 4, label: ARM_B, length: 0.15034798637847147, volume: 0.07336621454993836,
  height: 0.7597254004576658}
- {id: 5, label: BODY, length: 0.028353852765191274, volume: 0.031935881627620226,
  height: 0.8026315789473684}
- {id: 6, label: HEAD, length: 0.07975682576096035, volume: 0.09506781750924784, height: 0.9144736842105261}
- {id: 7, label: ARM_A, length: 0.205746849355031, volume: 0.1091245376078915, height: 0.6792763157894737}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 7]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
