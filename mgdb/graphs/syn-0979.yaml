id: syn-0979
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2172513635039948, volume: 0.11536798408717462, height: 0.6825491363907088}
- {id: 1, label: BODY_LEGS, length: 0.401115918399721, volume: 0.6345239124794605,
  height: 0.3703436673876472}
- {id: 2, label: HEAD, length: 0.1349836423609911, volume: 0.13975611865432847, height: 0.8896051571313456}
- {id: 3, label: ARM_A, length: 0.246649075735293, volume: 0.1103519847790366, height: 0.67312234293812}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
