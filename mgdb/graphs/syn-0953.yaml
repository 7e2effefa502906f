id: syn-0953
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2629563530487256, volume: 0.11178700520144583, height: 0.8400735294117646}
- {id: 1, label: BODY_LEGS, length: 0.36957214897579466, volume: 0.6619941814334831,
  height: 0.32393509127789044}
- {id: 2, label: HEAD, length: 0.10451514492675419, volume: 0.11690029092832582, height: 0.7698529411764705}
- {id: 3, label: ARM_A, length: 0.2629563530487256, volume: 0.10931852243674513, height: 0.8400735294117646}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
