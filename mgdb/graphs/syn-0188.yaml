id: syn-0188
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: kick_r
nodes:
- {id: 0, label: LEG_B, length: 0.36212497467729304, volume: 0.24583397034092644,
  height: 0.40288022479803315}
- {id: 1, label: LEG_A, length: 0.38737353971051264, volume: 0.2406359883809815, height: 0.26891006551518754}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.25050148561219426, volume: 0.513530041278092,
  height: 0.7876712328767123}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
