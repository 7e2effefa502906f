id: syn-2527
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09876104312867406, volume: 0.08603603603603603,
  height: 0.7126696832579185}
- {id: 1, label: BODY, length: 0.06876315130566622, volume: 0.10075075075075075, height: 0.6656804733727809}
- {id: 2, label: ARM_A, length: 0.020489956207987933, volume: 0.028753753753753754,
  height: 0.7638888888888888}
- {id: 3, label: LEG_B, length: 0.25883906799123046, volume: 0.2421921921921922, height: 0.4044566544566544}
- {id: 4, label: HEAD_UPARM, length: 0.08764903772116059, volume: 0.15750750750750753,
  height: 0.8969331322272499}
- {id: 5, label: LEG_A, length: 0.24871851894174246, volume: 0.2141891891891892, height: 0.27032187670485536}
- {id: 6, label: ARM_A, length: 0.2167792247035382, volume: 0.1705705705705706, height: 0.7278783308195073}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
