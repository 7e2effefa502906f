id: syn-1362
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 0
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.12519139635151993, volume: 0.0945823047940756, height: 0.6920077972709552}
- {id: 1, label: BODY, length: 0.08320620201592593, volume: 0.16084188644926592, height: 0.6587719298245613}
- {id: 2, label: UNLABELED, length: 0.027013548690905234, volume: 0.000909445238404573,
  height: 0.6063596491228069}
- {id: 3, label: HEAD, length: 0.10141182188381821, volume: 0.1520072755619072, height: 0.8874269005847951}
- {id: 4, label: LEG_B, length: 0.2800118630690137, volume: 0.2525659347797843, height: 0.2713815789473684}
- {id: 5, label: ARM_A, length: 0.14286226562661788, volume: 0.12277510718461737,
  height: 0.7202517162471397}
- {id: 6, label: LEG_A, length: 0.24030290236219912, volume: 0.21631804599194487,
  height: 0.28289473684210525}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 5]
- [4, 6]
