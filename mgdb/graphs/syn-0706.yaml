id: syn-0706
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_l+walk_r+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_l
  left_arm_pose: walk_r
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17438181747010464, volume: 0.10287929125138427,
  height: 0.8095878136200715}
- {id: 1, label: LEG_B, length: 0.2510536197015492, volume: 0.24518272425249169, height: 0.27789069557362245}
- {id: 2, label: BODY, length: 0.07890314658458283, volume: 0.19933554817275748, height: 0.6669753086419755}
- {id: 3, label: HEAD, length: 0.08729827523652701, volume: 0.12691029900332224, height: 0.8949652777777777}
- {id: 4, label: ARM_A, length: 0.15813239569694057, volume: 0.10155038759689923,
  height: 0.6967592592592593}
- {id: 5, label: LEG_A, length: 0.25023074531029577, volume: 0.22414174972314505,
  height: 0.260837542087542}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
