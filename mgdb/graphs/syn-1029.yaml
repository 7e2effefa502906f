id: syn-1029
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.2022042841572371, volume: 0.10645724258289703, height: 0.712106135986733}
- {id: 1, label: HEAD_UPARM, length: 0.08058812765462563, volume: 0.14773123909249564,
  height: 0.8948590381426202}
- {id: 2, label: BODY, length: 0.07158680436707113, volume: 0.15, height: 0.641025641025641}
- {id: 3, label: LEG_B, length: 0.280843009708679, volume: 0.2619546247818499, height: 0.26732192695061274}
- {id: 4, label: ARM_A, length: 0.024612192007910295, volume: 0.030715532286212915,
  height: 0.7549751243781094}
- {id: 5, label: ARM_B, length: 0.08728775133380211, volume: 0.09083769633507854,
  height: 0.6985074626865669}
- {id: 6, label: LEG_A, length: 0.2528778307706747, volume: 0.21230366492146596, height: 0.2695496874601352}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [3, 6]
- [4, 5]
