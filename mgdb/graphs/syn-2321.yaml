id: syn-2321
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+squat+t_pose+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: squat
  left_arm_pose: t_pose
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.15689443772059106, volume: 0.11854752580989675,
  height: 0.6597118728266269}
- {id: 1, label: LEG_B, length: 0.22877380809897505, volume: 0.254752580989676, height: 0.27204253433761627}
- {id: 2, label: LOWBODY, length: 0.06905855184554092, volume: 0.09163403346386613,
  height: 0.5828779599271403}
- {id: 3, label: BODY, length: 0.026846994920646138, volume: 0.023353506585973655,
  height: 0.7131147540983607}
- {id: 4, label: LEG_A, length: 0.24227338090123024, volume: 0.2791740833036668, height: 0.27825711820534943}
- {id: 5, label: HEAD_UPARM, length: 0.08956550994293089, volume: 0.14296902812388748,
  height: 0.8763661202185794}
- {id: 6, label: ARM_A, length: 0.18658731657008562, volume: 0.0895692417230331, height: 0.8060109289617485}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
