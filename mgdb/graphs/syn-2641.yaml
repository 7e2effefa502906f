id: syn-2641
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-1
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 1
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.1056104215813248, volume: 0.09511343804537521,
  height: 0.5936883629191323}
- {id: 1, label: BODY_LEGS, length: 0.15258098048403956, volume: 0.2895942408376963,
  height: 0.47435897435897434}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.24530347309048905, volume: 0.42386561954624774,
  height: 0.7948717948717948}
- {id: 3, label: LEG_A, length: 0.26454015726482055, volume: 0.10242146596858638,
  height: 0.15562678062678062}
- {id: 4, label: LEG_B, length: 0.23196496757932594, volume: 0.08900523560209422,
  height: 0.1923076923076923}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
