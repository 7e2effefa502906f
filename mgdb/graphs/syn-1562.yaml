id: syn-1562
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+legs_together+walk_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: legs_together
  left_arm_pose: walk_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.22694979487901024, volume: 0.09011776753712238,
  height: 0.832342954159592}
- {id: 1, label: BODY_LEGS, length: 0.43508807799510335, volume: 0.7155657962109575,
  height: 0.3704453441295546}
- {id: 2, label: UNLABELED, length: 0.01909812480552385, volume: 0.0049923195084485405,
  height: 0.8026315789473684}
- {id: 3, label: HEAD, length: 0.09755291442171621, volume: 0.1033026113671275, height: 0.9078947368421051}
- {id: 4, label: ARM_A, length: 0.22131108789864645, volume: 0.08602150537634408,
  height: 0.7194548872180452}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
