id: syn-1559
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+knee_raised_r+walk_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: knee_raised_r
  left_arm_pose: walk_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: LEG_B, length: 0.2084074467041069, volume: 0.24160801299404444, height: 0.4661324786324786}
- {id: 1, label: ARM_B, length: 0.19501616597099136, volume: 0.09542501353546293,
  height: 0.8292378917378919}
- {id: 2, label: BODY, length: 0.08142210325336198, volume: 0.19572279371954523, height: 0.6673789173789173}
- {id: 3, label: HEAD, length: 0.09090784330152053, volume: 0.11396859772604225, height: 0.8963046757164405}
- {id: 4, label: LEG_A, length: 0.26021945055935636, volume: 0.2623172712506768, height: 0.2597620244679068}
- {id: 5, label: ARM_A, length: 0.1640269902106628, volume: 0.09095831077422849, height: 0.6972934472934472}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
