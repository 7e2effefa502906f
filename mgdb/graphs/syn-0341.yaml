id: syn-0341
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.1906162171112184, volume: 0.09165505496206844, height: 0.8827220077220079}
- {id: 1, label: LEG_B, length: 0.3003651135661979, volume: 0.24709707385044127, height: 0.2596319723979298}
- {id: 2, label: BODY_ARM, length: 0.10162663557303604, volume: 0.2616504102802292,
  height: 0.6756756756756757}
- {id: 3, label: HEAD_UPARM, length: 0.10651725522200181, volume: 0.16271868710326676,
  height: 0.891891891891892}
- {id: 4, label: LEG_A, length: 0.3008747785275459, volume: 0.23687877380399447, height: 0.2596319723979298}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
