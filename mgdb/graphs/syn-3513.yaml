id: syn-3513
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1730157025965211, volume: 0.13734723623724632, height: 0.5742187500000001}
- {id: 1, label: LEG_B, length: 0.14195703031644546, volume: 0.08807041148110775,
  height: 0.1674107142857143}
- {id: 2, label: LEG_A, length: 0.08946120271431005, volume: 0.15607130844265052,
  height: 0.4077380952380952}
- {id: 3, label: BODY, length: 0.06514647087092951, volume: 0.12759277945958067, height: 0.594150641025641}
- {id: 4, label: HEAD, length: 0.09403911184361555, volume: 0.131629106402063, height: 0.8585526315789472}
- {id: 5, label: LEG_A, length: 0.23759198694457156, volume: 0.25484919834062114,
  height: 0.24900793650793643}
- {id: 6, label: ARM_A, length: 0.19878849471360668, volume: 0.10443995963673057,
  height: 0.7964527027027027}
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
