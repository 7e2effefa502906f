id: syn-1818
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.22490181145151514, volume: 0.09800862622740204,
  height: 0.6859925788497215}
- {id: 1, label: HEAD, length: 0.11769634062498341, volume: 0.1253556024593925, height: 0.9017857142857142}
- {id: 2, label: BODY_LEGS, length: 0.42385812648391136, volume: 0.6767000091768377,
  height: 0.3776540919398062}
- {id: 3, label: ARM_A, length: 0.23354372143959, volume: 0.09993576213636782, height: 0.696969696969697}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
