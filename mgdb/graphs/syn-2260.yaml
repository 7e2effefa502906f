id: syn-2260
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24294528451164404, volume: 0.11117074292724068,
  height: 0.6034795215657847}
- {id: 1, label: HEAD, length: 0.1301838403842017, volume: 0.13110480717626313, height: 0.7465667915106116}
- {id: 2, label: BODY_LEGS, length: 0.3833776012754555, volume: 0.6435635973319022,
  height: 0.2941609872904771}
- {id: 3, label: ARM_A, length: 0.24349327382869876, volume: 0.11416085256459403,
  height: 0.8254915730337078}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
