id: syn-1947
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.25343661696044845, volume: 0.09998129442573886,
  height: 0.8227654698242932}
- {id: 1, label: BODY_LEGS, length: 0.41072034085684256, volume: 0.6861204638982417,
  height: 0.3776540919398062}
- {id: 2, label: HEAD, length: 0.1068907300370746, volume: 0.11784511784511785, height: 0.9017857142857142}
- {id: 3, label: ARM_A, length: 0.22895231214563438, volume: 0.0960531238309016, height: 0.696969696969697}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
