id: syn-0552
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15902911643199977, volume: 0.08838355550576901,
  height: 0.766559829059829}
- {id: 1, label: BODY, length: 0.013053167031219138, volume: 0.014562563011089952,
  height: 0.7916666666666666}
- {id: 2, label: HEAD, length: 0.07754624896144251, volume: 0.11313991262462195, height: 0.9027777777777778}
- {id: 3, label: LEG_B, length: 0.24648035713563562, volume: 0.22280721406967627,
  height: 0.2777777777777778}
- {id: 4, label: LOWBODY, length: 0.08486463983143652, volume: 0.22067883947574776,
  height: 0.6666666666666666}
- {id: 5, label: ARM_A, length: 0.16511092406670985, volume: 0.10216198050856952,
  height: 0.7700617283950617}
- {id: 6, label: LEG_A, length: 0.25391554654155646, volume: 0.23826593480452563,
  height: 0.26697530864197516}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
