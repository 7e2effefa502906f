id: syn-0737
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.2476540441620856, volume: 0.22858033025236263, height: 0.264161220043573}
- {id: 1, label: LOWARM_A, length: 0.0731593331868435, volume: 0.08297850244054418,
  height: 0.5537037037037037}
- {id: 2, label: BODY, length: 0.029108250930135686, volume: 0.040814207082770795,
  height: 0.6506172839506172}
- {id: 3, label: HEAD_UPARM, length: 0.11914143138400246, volume: 0.19264721154844738,
  height: 0.8514887436456063}
- {id: 4, label: LOWBODY, length: 0.031650248700814614, volume: 0.03852944230968948,
  height: 0.574074074074074}
- {id: 5, label: LEG_A, length: 0.281541441858511, volume: 0.3169591857929172, height: 0.2858499525166191}
- {id: 6, label: ARM_A, length: 0.2177452497776071, volume: 0.09949112057326825, height: 0.8121399176954733}
edges:
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
