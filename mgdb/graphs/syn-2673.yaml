id: syn-2673
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: BODY, length: 0.08757042034326072, volume: 0.2059909292268748, height: 0.6897018970189701}
- {id: 1, label: ARM_B, length: 0.16838307506491335, volume: 0.10536863200084379,
  height: 0.7154471544715447}
- {id: 2, label: LEG_B, length: 0.25698485899083373, volume: 0.24427802974369792,
  height: 0.27059364933271973}
- {id: 3, label: LEG_A, length: 0.22796560113138517, volume: 0.24491087438033962,
  height: 0.46087398373983746}
- {id: 4, label: HEAD, length: 0.07486319738383278, volume: 0.10990401856344267, height: 0.9077743902439025}
- {id: 5, label: ARM_A, length: 0.18423284708577434, volume: 0.08954751608480119,
  height: 0.6910569105691059}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
