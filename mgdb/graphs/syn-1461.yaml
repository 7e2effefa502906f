id: syn-1461
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: UNLABELED, length: 0.04574857207209391, volume: 0.0015130500567393772,
  height: 0.5815789473684209}
- {id: 1, label: ARM_A, length: 0.2813743138976391, volume: 0.08573950321523138, height: 0.7504537205081669}
- {id: 2, label: BODY_LEGS, length: 0.5507133997313135, volume: 0.767872903795234,
  height: 0.3835428122545168}
- {id: 3, label: HEAD_UPARM, length: 0.12216371429895348, volume: 0.1448745429327954,
  height: 0.9078947368421051}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
