id: syn-1175
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.17491524432604488, volume: 0.10234899328859061,
  height: 0.6172032193158954}
- {id: 1, label: LEG_B, length: 0.15831177112253567, volume: 0.10261391734369482,
  height: 0.38082340195016257}
- {id: 2, label: LEG_A, length: 0.05823810369621292, volume: 0.10040621688449312,
  height: 0.5571205007824727}
- {id: 3, label: LOWBODY, length: 0.026379443921039435, volume: 0.03549982338396327,
  height: 0.6338028169014085}
- {id: 4, label: BODY, length: 0.042300846741547965, volume: 0.07762274814553162,
  height: 0.7112676056338029}
- {id: 5, label: HEAD_UPARM, length: 0.10200525748645828, volume: 0.19003885552808197,
  height: 0.8802816901408451}
- {id: 6, label: LEG_A, length: 0.25737195970542853, volume: 0.28965030024726246,
  height: 0.290263319044703}
- {id: 7, label: ARM_A, length: 0.18047737300073244, volume: 0.10181914517838221,
  height: 0.8484701311316174}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
