id: syn-1133
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.028080158510383865, volume: 0.0005077860528097494,
  height: 0.984375}
- {id: 1, label: UNLABELED, length: 0.014040079255191924, volume: 0.0010155721056194988,
  height: 0.96875}
- {id: 2, label: UNLABELED, length: 0.020350950868263586, volume: 0.0005077860528097494,
  height: 0.9765625}
- {id: 3, label: ARM_B, length: 0.1760853020344117, volume: 0.10291130670277589, height: 0.7686491935483872}
- {id: 4, label: LEG_B, length: 0.22246054788713335, volume: 0.2743737305348679, height: 0.21875000000000003}
- {id: 5, label: BODY, length: 0.05724634435414984, volume: 0.1369329722410291, height: 0.5312499999999999}
- {id: 6, label: UNLABELED, length: 0.015235791838672968, volume: 0.004908598510494244,
  height: 0.6423611111111109}
- {id: 7, label: HEAD, length: 0.08200921362003705, volume: 0.11814488828706837, height: 0.7805555555555554}
- {id: 8, label: LEG_A, length: 0.21833364941536898, volume: 0.25710900473933646,
  height: 0.21875000000000003}
- {id: 9, label: ARM_A, length: 0.1661579622163869, volume: 0.10358835477318888, height: 0.5366512345679012}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 9]
- [7, 9]
