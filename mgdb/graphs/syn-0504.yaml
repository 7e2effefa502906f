id: syn-0504
topology: ARM*2+BODY_LEGS+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: full~1-0
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: full
  seed: 1
  index: 0
  pose: full
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.16341953224657177, volume: 0.08113148896487411,
  height: 0.7677133655394522}
- {id: 1, label: HEAD_UPARM, length: 0.08575625861393729, volume: 0.13273235934100094,
  height: 0.915954415954416}
- {id: 2, label: BODY_UPARM, length: 0.0790536776646977, volume: 0.1580147135011916,
  height: 0.7426697530864198}
- {id: 3, label: LEG_B, length: 0.23514953877546185, volume: 0.16008703761268261,
  height: 0.20007507507507516}
- {id: 4, label: LEG_A, length: 0.23326968714770752, volume: 0.13397575380789556,
  height: 0.19298245614035084}
- {id: 5, label: BODY_LEGS, length: 0.10366564088630137, volume: 0.2447414775670915,
  height: 0.548900462962963}
- {id: 6, label: ARM_A, length: 0.09968566466532254, volume: 0.0893171692052637, height: 0.6271604938271605}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
