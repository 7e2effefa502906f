id: syn-1509
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.1054760911901688, volume: 0.08986784140969163, height: 0.6293260473588344}
- {id: 1, label: LEG_B, length: 0.2556331805073154, volume: 0.26016362492133416, height: 0.23446435379336636}
- {id: 2, label: LOWBODY, length: 0.07730083193484615, volume: 0.15846444304594084,
  height: 0.5737704918032787}
- {id: 3, label: BODY, length: 0.02094671442225252, volume: 0.018753933291378228,
  height: 0.7131147540983607}
- {id: 4, label: HEAD_UPARM, length: 0.0948795806328829, volume: 0.13631214600377597,
  height: 0.8688524590163935}
- {id: 5, label: LEG_A, length: 0.26286172534038554, volume: 0.24166142227816237,
  height: 0.23484559664506288}
- {id: 6, label: ARM_A, length: 0.18290187597214874, volume: 0.09477658904971681,
  height: 0.7868852459016393}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
