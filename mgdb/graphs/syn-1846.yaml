id: syn-1846
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18657705130926053, volume: 0.11953604294478527,
  height: 0.5812445442075072}
- {id: 1, label: HEAD, length: 0.07917748786209945, volume: 0.11388036809815952, height: 0.7589653145208701}
- {id: 2, label: LOWBODY, length: 0.07086496654376294, volume: 0.1651648773006135,
  height: 0.5249853027630805}
- {id: 3, label: BODY, length: 0.02806835932422668, volume: 0.04447852760736196, height: 0.642798353909465}
- {id: 4, label: LEG_B, length: 0.2430627461715646, volume: 0.2438650306748466, height: 0.2177150695669214}
- {id: 5, label: ARM_A, length: 0.15943437236772984, volume: 0.07505751533742332,
  height: 0.8393537570492304}
- {id: 6, label: LEG_A, length: 0.23281501642135605, volume: 0.2380176380368098, height: 0.23270625122476973}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
