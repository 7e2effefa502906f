id: syn-3423
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: wave_r+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: wave_r
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.214679717977165, volume: 0.11104372612044393, height: 0.8238351254480286}
- {id: 1, label: LEG_B, length: 0.23155328530249442, volume: 0.24349566377585052,
  height: 0.3553388347086771}
- {id: 2, label: LOWBODY, length: 0.0732970058850639, volume: 0.173024440536115, height: 0.5918195235083281}
- {id: 3, label: BODY, length: 0.016051698193809298, volume: 0.014919036933713383,
  height: 0.6989247311827957}
- {id: 4, label: LEG_A, length: 0.24111150070833026, volume: 0.2438595427254533, height: 0.23782416192283365}
- {id: 5, label: HEAD, length: 0.08380665811543479, volume: 0.12141427618412275, height: 0.8060299388572634}
- {id: 6, label: ARM_A, length: 0.13950013381770213, volume: 0.09224331372430104,
  height: 0.6750758202371105}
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
