id: syn-1465
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: LEG_B, length: 0.3279021143261192, volume: 0.2470789024550348, height: 0.4687304565353346}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.26957208821384165, volume: 0.49822764868058295,
  height: 0.7884615384615384}
- {id: 2, label: LEG_A, length: 0.40252579746003925, volume: 0.25469344886438233,
  height: 0.26018099547511314}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
