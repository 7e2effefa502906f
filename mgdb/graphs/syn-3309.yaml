id: syn-3309
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11561666678715449, volume: 0.09618702040330734,
  height: 0.7237282463186078}
- {id: 1, label: LEG_B, length: 0.28653953253370446, volume: 0.2484087799654988, height: 0.2680154580586497}
- {id: 2, label: BODY, length: 0.08991272991768032, volume: 0.12497769317708643, height: 0.6748759744861801}
- {id: 3, label: HEAD_UPARM, length: 0.1062161791597067, volume: 0.19713282969484267,
  height: 0.8910906785034877}
- {id: 4, label: LEG_A, length: 0.2860982248145995, volume: 0.23787995955029445, height: 0.2680154580586497}
- {id: 5, label: ARM_A, length: 0.11561666678715449, volume: 0.09541371720897031,
  height: 0.7237282463186078}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
