id: syn-2039
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02427136895710443, volume: 0.0013357504054956589,
  height: 0.9558441558441556}
- {id: 1, label: UNLABELED, length: 0.01841757701536095, volume: 0.0007632859459975194,
  height: 0.9675324675324675}
- {id: 2, label: ARM_B, length: 0.17654473345618985, volume: 0.10199408453391852,
  height: 0.8900991481636642}
- {id: 3, label: LEG_B, length: 0.26140164232873503, volume: 0.2545558629901727, height: 0.26785714285714285}
- {id: 4, label: ARM_A, length: 0.03661355285627667, volume: 0.07003148554527241,
  height: 0.7408781694495978}
- {id: 5, label: HEAD_UPARM, length: 0.09070850122566879, volume: 0.16305696021372007,
  height: 0.8958492487904253}
- {id: 6, label: BODY, length: 0.05369708746485183, volume: 0.10924530102089497, height: 0.6307359307359307}
- {id: 7, label: LEG_A, length: 0.26140164232873503, volume: 0.23499666062398628,
  height: 0.26785714285714285}
- {id: 8, label: LOWARM_A, length: 0.07694389436707745, volume: 0.06402060872054194,
  height: 0.6999666999667002}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
