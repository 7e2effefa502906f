id: syn-0317
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r+squat+hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
  left_arm_pose: squat
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2646167461242889, volume: 0.2410020612018392,
  height: 0.8931069958847736}
- {id: 1, label: LEG_B, length: 0.23076280616315428, volume: 0.2517837323608688, height: 0.4081196581196582}
- {id: 2, label: LOWBODY, length: 0.07098629745181965, volume: 0.17742191216109082,
  height: 0.6534900284900285}
- {id: 3, label: BODY, length: 0.015516081763965985, volume: 0.017440938639606784,
  height: 0.7623456790123457}
- {id: 4, label: LEG_A, length: 0.24099326585665806, volume: 0.2308546059933407, height: 0.2657407407407407}
- {id: 5, label: ARM_A, length: 0.17712480264011302, volume: 0.08149674964325353,
  height: 0.8301971326164875}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
