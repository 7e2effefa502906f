id: syn-1499
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+t_pose+t_pose+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: t_pose
  left_arm_pose: t_pose
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19193613736625323, volume: 0.10036081785380195,
  height: 0.7357954545454546}
- {id: 1, label: LEG_B, length: 0.24601731114494646, volume: 0.23960978217292528,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08564723066264886, volume: 0.21782707470265936, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.07171462401258792, volume: 0.11212080716290257, height: 0.908225108225108}
- {id: 4, label: LEG_A, length: 0.2424505908697293, volume: 0.22918615528531336, height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.162234105943834, volume: 0.10089536282239743, height: 0.8480913026367572}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
