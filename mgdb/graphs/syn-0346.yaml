id: syn-0346
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.19064559522502203, volume: 0.09792785878741367,
  height: 0.8346581875993642}
- {id: 1, label: LEG_B, length: 0.26538490391784725, volume: 0.2451266308518803, height: 0.2596319723979298}
- {id: 2, label: LOWBODY, length: 0.07383868887588509, volume: 0.170376055257099,
  height: 0.6554054054054054}
- {id: 3, label: BODY, length: 0.024495779846149944, volume: 0.027168073676132002,
  height: 0.7702702702702702}
- {id: 4, label: HEAD_UPARM, length: 0.08169844714776443, volume: 0.13737528779739064,
  height: 0.8986486486486487}
- {id: 5, label: LEG_A, length: 0.26286508039552486, volume: 0.22870299309286263,
  height: 0.2596319723979298}
- {id: 6, label: ARM_A, length: 0.1010715045918065, volume: 0.0933231005372218, height: 0.7133712660028448}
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
