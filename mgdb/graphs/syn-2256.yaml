id: syn-2256
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.19296904887079014, volume: 0.11934411013999537,
  height: 0.605688202247191}
- {id: 1, label: LEG_B, length: 0.20078839336046958, volume: 0.20442416273493696,
  height: 0.39532820816085157}
- {id: 2, label: BODY, length: 0.07422654868498892, volume: 0.14061412328873077, height: 0.5674157303370785}
- {id: 3, label: UNLABELED, length: 0.012091065526154732, volume: 0.0029391290896434376,
  height: 0.6516853932584269}
- {id: 4, label: HEAD, length: 0.0928978633233756, volume: 0.12584113233815453, height: 0.7528089887640449}
- {id: 5, label: ARM_A, length: 0.18243541559062998, volume: 0.10890246732152525,
  height: 0.8314606741573032}
- {id: 6, label: LEG_A, length: 0.24459166464359086, volume: 0.2979348750870137, height: 0.24179775280898874}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 6]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
