id: syn-1226
topology: ARM*2+BODY+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l+arm_on_body_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: LOWARM_A, length: 0.11647645017166022, volume: 0.08212177284342233,
  height: 0.6281094527363184}
- {id: 1, label: LOWBODY, length: 0.08061884398692426, volume: 0.04264692924486739,
  height: 0.7363184079601989}
- {id: 2, label: ARM_B, length: 0.0836086251999951, volume: 0.060269627279936566,
  height: 0.8006396588486141}
- {id: 3, label: BODY, length: 0.024334683138700273, volume: 0.022909507445589918,
  height: 0.764179104477612}
- {id: 4, label: LEG_B, length: 0.2704691929395883, volume: 0.22530619437835933, height: 0.26738259919912627}
- {id: 5, label: ARM_A, length: 0.07714807909443153, volume: 0.1589567362763239, height: 0.6562189054726366}
- {id: 6, label: HEAD_UPARM, length: 0.08740970782596731, volume: 0.1752577319587629,
  height: 0.880597014925373}
- {id: 7, label: LEG_A, length: 0.25993441764273306, volume: 0.2325315005727377, height: 0.2876687988628286}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 7]
