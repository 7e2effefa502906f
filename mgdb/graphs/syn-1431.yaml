id: syn-1431
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.23705081506590633, volume: 0.23770601634731342,
  height: 0.3943376068376068}
- {id: 1, label: ARM_B, length: 0.16875804576942383, volume: 0.09955781857162, height: 0.7554945054945055}
- {id: 2, label: BODY, length: 0.08266857986641675, volume: 0.2048773951494037, height: 0.6797385620915033}
- {id: 3, label: LEG_A, length: 0.26075924096103303, volume: 0.25686721157711373,
  height: 0.25393162393162394}
- {id: 4, label: HEAD, length: 0.08343716458620747, volume: 0.10625753718343828, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.16732615375101267, volume: 0.09473402117111081,
  height: 0.7554945054945055}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
