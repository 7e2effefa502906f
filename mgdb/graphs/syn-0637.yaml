id: syn-0637
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+knee_raised_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17491436843394959, volume: 0.1053397514832643, height: 0.7378472222222222}
- {id: 1, label: BODY, length: 0.08338217491549037, volume: 0.19086533079592521, height: 0.6260416666666666}
- {id: 2, label: HEAD, length: 0.0931025945501835, volume: 0.12313892309414531, height: 0.8818359374999999}
- {id: 3, label: LEG_B, length: 0.23683201999855885, volume: 0.24583006828613008,
  height: 0.2574013157894736}
- {id: 4, label: ARM_A, length: 0.17300312673614965, volume: 0.10522780700772418,
  height: 0.8286132812499999}
- {id: 5, label: LEG_A, length: 0.2387657153656681, volume: 0.2295981193328109, height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
