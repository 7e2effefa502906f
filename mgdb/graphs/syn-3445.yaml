id: syn-3445
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1840578614919487, volume: 0.10776233239020791, height: 0.84037558685446}
- {id: 1, label: BODY, length: 0.069646107067371, volume: 0.14884979702300405, height: 0.6348862405200434}
- {id: 2, label: HEAD, length: 0.08788207127470307, volume: 0.1402386517406815, height: 0.8724981467753893}
- {id: 3, label: LEG_B, length: 0.2530633778148251, volume: 0.27075901094845617, height: 0.2822894815702727}
- {id: 4, label: ARM_A, length: 0.1811759831096289, volume: 0.11065321687784475, height: 0.8407668231611893}
- {id: 5, label: LEG_A, length: 0.22417459924152328, volume: 0.22173699101980565,
  height: 0.2813839559093694}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
