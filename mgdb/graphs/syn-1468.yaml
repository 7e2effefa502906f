id: syn-1468
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.029433724303556102, volume: 0.001059322033898305,
  height: 0.5666666666666665}
- {id: 1, label: ARM_B, length: 0.183553258599846, volume: 0.09864936440677965, height: 0.7338638373121134}
- {id: 2, label: LEG_B, length: 0.22211217179553988, volume: 0.24629237288135594,
  height: 0.4687304565353346}
- {id: 3, label: BODY, length: 0.01984523574953462, volume: 0.01999470338983051, height: 0.7756410256410255}
- {id: 4, label: HEAD_UPARM, length: 0.0903411640594033, volume: 0.1408898305084746,
  height: 0.8974358974358974}
- {id: 5, label: LEG_A, length: 0.2732136710293834, volume: 0.24682203389830507, height: 0.26018099547511314}
- {id: 6, label: LOWBODY, length: 0.08053522353739953, volume: 0.15148305084745764,
  height: 0.6666666666666665}
- {id: 7, label: ARM_A, length: 0.10096555092533707, volume: 0.0948093220338983, height: 0.7115384615384616}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [3, 7]
- [5, 6]
- [6, 7]
