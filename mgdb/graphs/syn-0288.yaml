id: syn-0288
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.20283389263959356, volume: 0.09651053127947187,
  height: 0.8586601307189543}
- {id: 1, label: BODY, length: 0.0986217137601783, volume: 0.22209996856334488, height: 0.6535947712418301}
- {id: 2, label: HEAD, length: 0.08365337505830785, volume: 0.11521534108770828, height: 0.8949652777777777}
- {id: 3, label: LEG_B, length: 0.25183499917575974, volume: 0.2527507073247407, height: 0.25966183574879215}
- {id: 4, label: LEG_A, length: 0.23100693697891264, volume: 0.21675573718956306,
  height: 0.27083333333333337}
- {id: 5, label: ARM_A, length: 0.1320490823872479, volume: 0.09666771455517134, height: 0.7136243386243387}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
