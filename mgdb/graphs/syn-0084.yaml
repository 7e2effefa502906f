id: syn-0084
topology: BODY+HEAD_BODY_ARMS+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: upper_arms_on_body~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arms_on_body
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.024546444169201667, volume: 0.003698772007693446,
  height: 0.7187500000000001}
- {id: 1, label: LOWARM_B, length: 0.045152677565826145, volume: 0.057256990679094545,
  height: 0.6984126984126984}
- {id: 2, label: UNLABELED, length: 0.039251510964990015, volume: 0.005326231691078562,
  height: 0.7037037037037036}
- {id: 3, label: LOWARM_A, length: 0.11435135982768262, volume: 0.04793608521970706,
  height: 0.7529761904761907}
- {id: 4, label: LEG_B, length: 0.27618841844109865, volume: 0.22814025743453173,
  height: 0.2853535353535353}
- {id: 5, label: LOWBODY, length: 0.04384668153472006, volume: 0.09128569314987425,
  height: 0.6319444444444444}
- {id: 6, label: BODY, length: 0.02231696948829778, volume: 0.018050007397544015,
  height: 0.701388888888889}
- {id: 7, label: HEAD_BODY_ARMS, length: 0.14176393935888176, volume: 0.3271193963604083,
  height: 0.8611111111111109}
- {id: 8, label: LEG_A, length: 0.29258199864930134, volume: 0.22118656606006806,
  height: 0.29231266149870794}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [3, 6]
- [3, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
