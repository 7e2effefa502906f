id: syn-2224
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1478189785762981, volume: 0.10747768694217355, height: 0.6848290598290598}
- {id: 1, label: LEG_B, length: 0.2585274237619545, volume: 0.24960624015600388, height: 0.2764423076923077}
- {id: 2, label: BODY, length: 0.08470855092753578, volume: 0.15945398634965874, height: 0.6666666666666669}
- {id: 3, label: UNLABELED, length: 0.01304711538756614, volume: 0.006750168754218856,
  height: 0.7692307692307692}
- {id: 4, label: LEG_A, length: 0.22206917837621157, volume: 0.225905647641191, height: 0.4685897435897436}
- {id: 5, label: HEAD_UPARM, length: 0.0966364007646955, volume: 0.15592889822245556,
  height: 0.8910256410256411}
- {id: 6, label: ARM_A, length: 0.1771923522057386, volume: 0.09487737193429836, height: 0.6843501326259945}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
