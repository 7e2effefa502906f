id: syn-2831
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+t_pose+squat+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: t_pose
  left_arm_pose: squat
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18368577459104427, volume: 0.09471747131413726,
  height: 0.8588414634146341}
- {id: 1, label: UNLABELED, length: 0.010970178748980087, volume: 0.008984628707512448,
  height: 0.7999999999999999}
- {id: 2, label: HEAD, length: 0.07585015868785525, volume: 0.11463520242476728, height: 0.9062499999999999}
- {id: 3, label: LEG_B, length: 0.23903782801271936, volume: 0.2534098289673089, height: 0.28356481481481477}
- {id: 4, label: BODY, length: 0.076335304841231, volume: 0.18759471747131415, height: 0.69375}
- {id: 5, label: ARM_A, length: 0.17508292710545065, volume: 0.09298549469582161,
  height: 0.8577702702702702}
- {id: 6, label: LEG_A, length: 0.23903782801271936, volume: 0.24767265641913835,
  height: 0.28356481481481477}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
