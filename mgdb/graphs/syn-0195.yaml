id: syn-0195
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24549083399743873, volume: 0.09305064782096584,
  height: 0.7442922374429224}
- {id: 1, label: BODY_LEGS, length: 0.46286684090411206, volume: 0.660924617196702,
  height: 0.35159817351598166}
- {id: 2, label: BODY, length: 0.02877845097086423, volume: 0.01958186101295642, height: 0.773972602739726}
- {id: 3, label: HEAD_UPARM, length: 0.12422455753390409, volume: 0.14090106007067138,
  height: 0.8972602739726028}
- {id: 4, label: ARM_A, length: 0.13863931659368084, volume: 0.08554181389870437,
  height: 0.7123287671232875}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
