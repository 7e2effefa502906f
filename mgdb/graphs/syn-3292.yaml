id: syn-3292
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02319168692464249, volume: 0.0005738880918220947,
  height: 0.9907407407407408}
- {id: 1, label: UNLABELED, length: 0.018861990211460452, volume: 0.0018651362984218078,
  height: 0.9583333333333331}
- {id: 2, label: UNLABELED, length: 0.017249896350096897, volume: 0.0010043041606886656,
  height: 0.9386574074074073}
- {id: 3, label: ARM_A, length: 0.17451819282349124, volume: 0.1069583931133429, height: 0.7643097643097643}
- {id: 4, label: LEG_B, length: 0.23580833778113472, volume: 0.2634146341463415, height: 0.22577519379844954}
- {id: 5, label: BODY, length: 0.0622888180445019, volume: 0.15351506456241032, height: 0.528395061728395}
- {id: 6, label: LEG_A, length: 0.24473754118403385, volume: 0.25351506456241035,
  height: 0.2196969696969696}
- {id: 7, label: HEAD_UPARM, length: 0.2233435366806384, volume: 0.2191535150645624,
  height: 0.7986649440137812}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
