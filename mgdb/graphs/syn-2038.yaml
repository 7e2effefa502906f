id: syn-2038
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2693169266531392, volume: 0.09685937942091861, height: 0.8225108225108224}
- {id: 1, label: BODY_LEGS, length: 0.436575023601462, volume: 0.6407620484768463,
  height: 0.358008658008658}
- {id: 2, label: BODY, length: 0.033541622861364674, volume: 0.01990002829387909,
  height: 0.7662337662337662}
- {id: 3, label: HEAD_UPARM, length: 0.1176494356694708, volume: 0.15750259360558333,
  height: 0.8961038961038961}
- {id: 4, label: ARM_A, length: 0.1429169912145634, volume: 0.0849759502027728, height: 0.7203972498090144}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
