id: syn-2761
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.20691757868734484, volume: 0.15072278911564627,
  height: 0.705955955955956}
- {id: 1, label: LEG_B, length: 0.2369164764938519, volume: 0.2000425170068027, height: 0.24722396815420064}
- {id: 2, label: UNLABELED, length: 0.014402995052785035, volume: 0.009885204081632652,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.06959318451353308, volume: 0.16677295918367346, height: 0.6427364864864864}
- {id: 4, label: HEAD, length: 0.08578493238781923, volume: 0.11458333333333333, height: 0.8843843843843843}
- {id: 5, label: LEG_A, length: 0.2322137467905177, volume: 0.2532950680272109, height: 0.28349626221966656}
- {id: 6, label: ARM_A, length: 0.1541710860741481, volume: 0.10469812925170069, height: 0.7345559845559846}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
