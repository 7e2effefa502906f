id: syn-2209
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2359649427030308, volume: 0.10903971998173795, height: 0.8549019607843137}
- {id: 1, label: BODY_LEGS, length: 0.3453178862234429, volume: 0.6440420027393091,
  height: 0.3623280423280424}
- {id: 2, label: HEAD, length: 0.17849218798723424, volume: 0.14213970476335414, height: 0.9324444444444445}
- {id: 3, label: ARM_A, length: 0.240224983086292, volume: 0.10477857251559886, height: 0.8549019607843137}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
