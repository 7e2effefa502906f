id: syn-2709
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.3789648462007348, volume: 0.25042158516020235, height: 0.29638028050726467}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.23257093694577582, volume: 0.49357082630691396,
  height: 0.802219728145654}
- {id: 2, label: LEG_A, length: 0.3884642168534894, volume: 0.25600758853288363, height: 0.2816555872111427}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
