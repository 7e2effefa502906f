id: syn-2364
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18904822695659856, volume: 0.11472949651084263,
  height: 0.8463317911434236}
- {id: 1, label: LEG_B, length: 0.24081046242415644, volume: 0.23921362647257446,
  height: 0.22830504422663153}
- {id: 2, label: BODY, length: 0.07507525827607209, volume: 0.18668867712163276, height: 0.5730337078651685}
- {id: 3, label: UNLABELED, length: 0.015232102125205463, volume: 0.008479027538080587,
  height: 0.675405742821473}
- {id: 4, label: LEG_A, length: 0.23866062670764562, volume: 0.23516170180835894,
  height: 0.24157303370786515}
- {id: 5, label: HEAD, length: 0.07994013022496867, volume: 0.11878142117505813, height: 0.7797284644194755}
- {id: 6, label: ARM_A, length: 0.16123319328535313, volume: 0.09694604937345237,
  height: 0.8428257781221747}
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
