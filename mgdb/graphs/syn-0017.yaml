id: syn-0017
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.16059900783723924, volume: 0.09353295261614446,
  height: 0.7551351351351351}
- {id: 1, label: LEG_B, length: 0.2752370906235993, volume: 0.24648865565673717, height: 0.2596319723979298}
- {id: 2, label: LOWBODY, length: 0.07657988680452972, volume: 0.1717857694088594,
  height: 0.6554054054054054}
- {id: 3, label: BODY, length: 0.025405164641533695, volume: 0.02762772032721099,
  height: 0.7702702702702702}
- {id: 4, label: HEAD_UPARM, length: 0.08473143185407976, volume: 0.13674949837937952,
  height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.2726237208164622, volume: 0.22997376138292946, height: 0.2596319723979298}
- {id: 6, label: ARM_A, length: 0.10482369742255623, volume: 0.093841642228739, height: 0.7133712660028448}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
