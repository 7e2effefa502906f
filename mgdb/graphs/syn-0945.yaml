id: syn-0945
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.027976079343076974, volume: 0.00069856793573175,
  height: 0.5943661971830987}
- {id: 1, label: ARM_B, length: 0.16846241881719656, volume: 0.10530911631156131,
  height: 0.7410617551462622}
- {id: 2, label: LEG_B, length: 0.22833684395528847, volume: 0.22336709745022706,
  height: 0.2746478873239437}
- {id: 3, label: BODY, length: 0.07912201930044344, volume: 0.20249738037024104, height: 0.6558098591549295}
- {id: 4, label: HEAD, length: 0.08139206105512566, volume: 0.12949703108627314, height: 0.8934859154929576}
- {id: 5, label: LEG_A, length: 0.2326886004357063, volume: 0.23445686342996858, height: 0.26190476190476186}
- {id: 6, label: ARM_A, length: 0.18202197709316245, volume: 0.10417394341599723,
  height: 0.7303822937625755}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
