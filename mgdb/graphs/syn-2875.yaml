id: syn-2875
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together+arm_on_body_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: arm_on_body_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03714087697264906, volume: 0.0005062265870203503,
  height: 0.7961847389558234}
- {id: 1, label: ARM_A, length: 0.2816168853547213, volume: 0.08413485876278222, height: 0.8237656508386488}
- {id: 2, label: BODY_LEGS, length: 0.5384122736468594, volume: 0.7578212007694644,
  height: 0.37536059731885285}
- {id: 3, label: HEAD_UPARM, length: 0.1428299640257703, volume: 0.157537713880733,
  height: 0.8975903614457832}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
