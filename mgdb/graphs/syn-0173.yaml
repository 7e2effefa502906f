id: syn-0173
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.024677818943399942, volume: 0.00375037503750375,
  height: 0.4702380952380953}
- {id: 1, label: ARM_B, length: 0.21859177546713301, volume: 0.10096009600960094,
  height: 0.6230867346938775}
- {id: 2, label: UNLABELED, length: 0.022268497002190597, volume: 0.00075007500750075,
  height: 0.47916666666666663}
- {id: 3, label: HEAD, length: 0.09658911554543947, volume: 0.1032103210321032, height: 0.7674319727891157}
- {id: 4, label: BODY_LEGS, length: 0.428795110777734, volume: 0.7098709870987098,
  height: 0.31749231950844853}
- {id: 5, label: ARM_A, length: 0.2090776822641028, volume: 0.08145814581458145, height: 0.8450176366843035}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
