id: syn-0186
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: LEG_B, length: 0.3976888957996233, volume: 0.25900488400488403, height: 0.26900933095096274}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.24195222768831404, volume: 0.4964896214896215,
  height: 0.7942259537487111}
- {id: 2, label: LEG_A, length: 0.36035887651206255, volume: 0.2445054945054945, height: 0.44694498804087845}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
