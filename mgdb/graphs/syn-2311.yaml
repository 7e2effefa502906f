id: syn-2311
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.164099301912262, volume: 0.09529181708784597, height: 0.7368421052631579}
- {id: 1, label: BODY, length: 0.013372556038398127, volume: 0.013989169675090252,
  height: 0.7763157894736842}
- {id: 2, label: HEAD, length: 0.08520041806406531, volume: 0.12620336943441637, height: 0.894736842105263}
- {id: 3, label: LEG_B, length: 0.2463858759860486, volume: 0.2370637785800241, height: 0.28289473684210525}
- {id: 4, label: LOWBODY, length: 0.07038693928209948, volume: 0.17381167268351386,
  height: 0.6644736842105263}
- {id: 5, label: ARM_A, length: 0.17239095393445192, volume: 0.11574909747292418,
  height: 0.842857142857143}
- {id: 6, label: LEG_A, length: 0.24816395478267458, volume: 0.2378910950661853, height: 0.2673572228443448}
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
