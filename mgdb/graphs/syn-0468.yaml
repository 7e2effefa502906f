id: syn-0468
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 1
  pose: arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.03140789466663888, volume: 0.002437215216700223,
  height: 0.5273972602739726}
- {id: 1, label: ARM_B, length: 0.15255444139993135, volume: 0.10395252728621383,
  height: 0.7170706006322445}
- {id: 2, label: UNLABELED, length: 0.018932751877517428, volume: 0.000529829394934831,
  height: 0.541095890410959}
- {id: 3, label: LEG_B, length: 0.24410662471628544, volume: 0.25633146126947126,
  height: 0.2885844748858447}
- {id: 4, label: BODY, length: 0.04743801749601888, volume: 0.0915545194447388, height: 0.7123287671232875}
- {id: 5, label: HEAD_UPARM, length: 0.09464823520881777, volume: 0.16774398643636748,
  height: 0.8835616438356165}
- {id: 6, label: LOWBODY, length: 0.03373935996604877, volume: 0.04535339620642153,
  height: 0.6232876712328766}
- {id: 7, label: LEG_A, length: 0.26502747792770537, volume: 0.22274027763060295,
  height: 0.2760128242494899}
- {id: 8, label: ARM_A, length: 0.11214519674103601, volume: 0.10935678711454912,
  height: 0.6467195385724585}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
