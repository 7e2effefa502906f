id: syn-2926
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_r+head_on_shoulder_l+rest
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.022555546655964168, volume: 0.0009352592746544736,
  height: 0.6466244725738395}
- {id: 1, label: ARM_A, length: 0.16110918113512782, volume: 0.08760261872596901,
  height: 0.7874667916862009}
- {id: 2, label: BODY, length: 0.08450237825139967, volume: 0.2079393120648446, height: 0.7273792780121894}
- {id: 3, label: LEG_B, length: 0.26359185232186916, volume: 0.2547022757975683, height: 0.2887861084063615}
- {id: 4, label: HEAD_UPARM, length: 0.21098522550814908, volume: 0.2075236412761093,
  height: 0.962025316455696}
- {id: 5, label: LEG_A, length: 0.25725581612749004, volume: 0.24129689286085415,
  height: 0.30388357874795485}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
