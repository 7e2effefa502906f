id: syn-1683
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_r+head_on_shoulder_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.040358058980369614, volume: 0.004651162790697674,
  height: 0.7638888888888888}
- {id: 1, label: ARM_A, length: 0.17939635881259705, volume: 0.10232558139534885,
  height: 0.8410011574074073}
- {id: 2, label: LEG_B, length: 0.25187225661459955, volume: 0.23901808785529716,
  height: 0.26812450748620953}
- {id: 3, label: BODY, length: 0.09050683740705198, volume: 0.23229974160206718, height: 0.701388888888889}
- {id: 4, label: HEAD_UPARM, length: 0.20301144539292978, volume: 0.20697674418604653,
  height: 0.9593079922027291}
- {id: 5, label: LEG_A, length: 0.234855042792452, volume: 0.21472868217054264, height: 0.2840223944875107}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
