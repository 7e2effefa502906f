id: syn-3180
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+legs_together+walk_r+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: legs_together
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.25162805669830224, volume: 0.09988818486768543,
  height: 0.8221544715447155}
- {id: 1, label: BODY_LEGS, length: 0.42462737462521744, volume: 0.6675363399180022,
  height: 0.37250554323725055}
- {id: 2, label: BODY, length: 0.02649423364269682, volume: 0.011777860603801713,
  height: 0.7865853658536586}
- {id: 3, label: HEAD, length: 0.11349015404312103, volume: 0.12426388371226238, height: 0.9024390243902439}
- {id: 4, label: ARM_A, length: 0.18376018099066246, volume: 0.09653373089824821,
  height: 0.7179878048780488}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
