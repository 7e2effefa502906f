id: syn-2541
topology: BODY+BODY_LEGS+HEAD_UPARM+LEG/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+legs_together+head_on_shoulder_l+hands_on_hips
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: legs_together
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LEG_A, length: 0.2768528703152742, volume: 0.19946272666218937, height: 0.745945945945946}
- {id: 1, label: BODY, length: 0.10974997463193123, volume: 0.1878964256398776, height: 0.6891891891891893}
- {id: 2, label: HEAD_UPARM, length: 0.31121435277303133, volume: 0.21968509812700543,
  height: 0.9475546975546975}
- {id: 3, label: BODY_LEGS, length: 0.3021828022797633, volume: 0.3929557495709275,
  height: 0.2663288288288289}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
