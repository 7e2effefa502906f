id: syn-1554
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23163883208482505, volume: 0.09196440087707984,
  height: 0.7928692699490658}
- {id: 1, label: BODY_LEGS, length: 0.4289323365520979, volume: 0.7162388752740875,
  height: 0.3704453441295546}
- {id: 2, label: UNLABELED, length: 0.019022195945401593, volume: 0.00812588675351477,
  height: 0.8026315789473684}
- {id: 3, label: HEAD, length: 0.0971650710250963, volume: 0.10202502257190767, height: 0.9078947368421051}
- {id: 4, label: ARM_A, length: 0.2232415643925792, volume: 0.0816458145234103, height: 0.8511513157894738}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
