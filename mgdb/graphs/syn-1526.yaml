id: syn-1526
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+legs_together+rest+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: legs_together
  left_arm_pose: rest
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23140629110689379, volume: 0.09166559979516067,
  height: 0.8322014714204864}
- {id: 1, label: BODY_LEGS, length: 0.43257486351391244, volume: 0.7078479067981052,
  height: 0.36403508771929816}
- {id: 2, label: BODY, length: 0.022022678646786486, volume: 0.017155293816412752,
  height: 0.8011695906432749}
- {id: 3, label: HEAD, length: 0.10035469388497593, volume: 0.1024196645755985, height: 0.9078947368421051}
- {id: 4, label: ARM_A, length: 0.21364147284743137, volume: 0.08091153501472281,
  height: 0.763157894736842}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
