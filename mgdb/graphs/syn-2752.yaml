id: syn-2752
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.20207221823204508, volume: 0.15064272814193136,
  height: 0.705955955955956}
- {id: 1, label: LEG_B, length: 0.23136863597834487, volume: 0.19993625836608941,
  height: 0.24722396815420064}
- {id: 2, label: UNLABELED, length: 0.014065722100388405, volume: 0.00987995325613513,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.06796353049216174, volume: 0.16668437267608624, height: 0.6427364864864864}
- {id: 4, label: HEAD, length: 0.08377611843547461, volume: 0.11611600977371718, height: 0.8843843843843843}
- {id: 5, label: LEG_A, length: 0.2267760294490834, volume: 0.25220439817273976, height: 0.28349626221966656}
- {id: 6, label: ARM_A, length: 0.17397774531250176, volume: 0.10453627961330073,
  height: 0.8294375456537618}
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
