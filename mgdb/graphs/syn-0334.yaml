id: syn-0334
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+squat+reach_side_l+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: squat
  left_arm_pose: reach_side_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.0935215822586601, volume: 0.07164971251658558, height: 0.49369747899159666}
- {id: 1, label: LOWBODY, length: 0.07197819844984805, volume: 0.1301783871443314,
  height: 0.47058823529411764}
- {id: 2, label: BODY, length: 0.029841250628434197, volume: 0.04231166150670794,
  height: 0.5754901960784314}
- {id: 3, label: HEAD_UPARM, length: 0.10094228046235099, volume: 0.1514079315936901,
  height: 0.7202614379084967}
- {id: 4, label: LEG_B, length: 0.25952212022859195, volume: 0.2500368568480023, height: 0.201510333863275}
- {id: 5, label: ARM_A, length: 0.1823887553033536, volume: 0.08978328173374611, height: 0.8086419753086419}
- {id: 6, label: LEG_A, length: 0.2618058126687611, volume: 0.26463216865693645, height: 0.2100301659125188}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
