id: syn-2483
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.21124033538757256, volume: 0.12118478424297098,
  height: 0.799786628733997}
- {id: 1, label: LEG_B, length: 0.26043142466425967, volume: 0.25116523831002857,
  height: 0.28289473684210525}
- {id: 2, label: BODY, length: 0.01084607187408724, volume: 0.01187791309577507, height: 0.7499999999999999}
- {id: 3, label: HEAD_UPARM, length: 0.10090345105466772, volume: 0.18064952638700946,
  height: 0.8815789473684209}
- {id: 4, label: LOWBODY, length: 0.06727515029118641, volume: 0.13058186738836264,
  height: 0.6513157894736842}
- {id: 5, label: LEG_A, length: 0.2623108651651302, volume: 0.232822132010224, height: 0.2673572228443448}
- {id: 6, label: ARM_A, length: 0.08699270156309616, volume: 0.07171853856562922,
  height: 0.7171052631578948}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
