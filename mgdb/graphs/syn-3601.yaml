id: syn-3601
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+knee_raised_r+knee_raised_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.045225450697135634, volume: 0.0017244564882675372,
  height: 0.8284566838783706}
- {id: 1, label: ARM_B, length: 0.1685710473293796, volume: 0.10248198558847078, height: 0.839733935742972}
- {id: 2, label: LEG_B, length: 0.2085146159257703, volume: 0.22387140481616064, height: 0.45754446356855993}
- {id: 3, label: LOWBODY, length: 0.07336181253988158, volume: 0.16265319948266307,
  height: 0.6691767068273092}
- {id: 4, label: LEG_A, length: 0.2527058884291306, volume: 0.2738190552441954, height: 0.27247451343836876}
- {id: 5, label: BODY, length: 0.01630387732023117, volume: 0.012933423662006529,
  height: 0.783132530120482}
- {id: 6, label: HEAD, length: 0.08512329698919822, volume: 0.13031964032764673, height: 0.9031419796834397}
- {id: 7, label: ARM_A, length: 0.1501940107692728, volume: 0.0921968343905894, height: 0.7647733792312105}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 7]
- [6, 7]
