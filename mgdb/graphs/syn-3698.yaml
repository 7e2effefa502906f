id: syn-3698
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.21246846328228436, volume: 0.13999885994413724,
  height: 0.571986607142857}
- {id: 1, label: LEG_B, length: 0.1787975988492469, volume: 0.08955138801801289, height: 0.1674107142857143}
- {id: 2, label: LEG_A, length: 0.11401997128194054, volume: 0.16844325371943225,
  height: 0.4077380952380952}
- {id: 3, label: LOWARM_A, length: 0.07613481052632948, volume: 0.1416519409451063,
  height: 0.6008184523809523}
- {id: 4, label: HEAD_UPARM, length: 0.12156189764671328, volume: 0.19637462235649547,
  height: 0.8515625}
- {id: 5, label: LEG_A, length: 0.2970172584134855, volume: 0.2639799350168158, height: 0.24937996031746026}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
