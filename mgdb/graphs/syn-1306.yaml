id: syn-1306
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.034773295134702877, volume: 0.0015280784413599896,
  height: 0.5815789473684209}
- {id: 1, label: ARM_B, length: 0.21939754391366267, volume: 0.09041130778046605,
  height: 0.7504537205081669}
- {id: 2, label: BODY_LEGS, length: 0.40212007764631214, volume: 0.720488985101235,
  height: 0.3771929824561402}
- {id: 3, label: HEAD, length: 0.08900565676157352, volume: 0.09996179803896599, height: 0.9135338345864662}
- {id: 4, label: ARM_A, length: 0.21993013140904608, volume: 0.08646377180695275,
  height: 0.7504537205081669}
- {id: 5, label: UNLABELED, length: 0.034773295134702877, volume: 0.0011460588310199923,
  height: 0.5815789473684209}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
