id: syn-1527
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+t_pose+rest+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: t_pose
  left_arm_pose: rest
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02007605564938844, volume: 0.0009449244060475161,
  height: 0.9577922077922079}
- {id: 1, label: ARM_B, length: 0.1810656385813157, volume: 0.095707343412527, height: 0.8902191558441558}
- {id: 2, label: UNLABELED, length: 0.02160404338170496, volume: 0.001349892008639309,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.24177276875776782, volume: 0.24460043196544276,
  height: 0.26300909974379355}
- {id: 4, label: BODY, length: 0.09079875959551242, volume: 0.2448704103671706, height: 0.6824194324194325}
- {id: 5, label: HEAD, length: 0.06926178937051068, volume: 0.10704643628509718, height: 0.9141929499072355}
- {id: 6, label: LEG_A, length: 0.23310553737290096, volume: 0.2220572354211663, height: 0.25685425685425683}
- {id: 7, label: ARM_A, length: 0.1423154072908991, volume: 0.08342332613390928, height: 0.761434217955957}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
