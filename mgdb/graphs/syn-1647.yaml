id: syn-1647
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together+upper_arm_on_body_l+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.24893068809688593, volume: 0.08977587509443465,
  height: 0.7928692699490658}
- {id: 1, label: BODY_LEGS, length: 0.45334011402906216, volume: 0.6669604633593553,
  height: 0.3573517126148705}
- {id: 2, label: BODY, length: 0.03406297733352921, volume: 0.0215311004784689, height: 0.7894736842105263}
- {id: 3, label: HEAD_UPARM, length: 0.10917480003400655, volume: 0.1317048602367162,
  height: 0.9078947368421051}
- {id: 4, label: ARM_A, length: 0.15449142050651613, volume: 0.09002770083102493,
  height: 0.724342105263158}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
