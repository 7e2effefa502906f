id: syn-1517
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+t_pose+a_pose+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: t_pose
  left_arm_pose: a_pose
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.01939440205234791, volume: 0.0009491525423728813,
  height: 0.9577922077922079}
- {id: 1, label: ARM_B, length: 0.1702808759187179, volume: 0.09450847457627119, height: 0.8896103896103896}
- {id: 2, label: UNLABELED, length: 0.020870509158700975, volume: 0.0013559322033898306,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.2322717585299233, volume: 0.2431186440677966, height: 0.2631857937980387}
- {id: 4, label: BODY, length: 0.08049688403733131, volume: 0.23077966101694916, height: 0.6818181818181819}
- {id: 5, label: UNLABELED, length: 0.013413350211054435, volume: 0.008677966101694915,
  height: 0.8066378066378066}
- {id: 6, label: LEG_A, length: 0.2289043191141623, volume: 0.23254237288135593, height: 0.2631857937980387}
- {id: 7, label: HEAD, length: 0.06509415071598915, volume: 0.1064406779661017, height: 0.9149659863945577}
- {id: 8, label: ARM_A, length: 0.1692737502617727, volume: 0.0816271186440678, height: 0.7313131313131314}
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
- [5, 7]
- [5, 8]
- [7, 8]
