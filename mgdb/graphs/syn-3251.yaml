id: syn-3251
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.20217627925135434, volume: 0.09854748603351955,
  height: 0.8436536845054637}
- {id: 1, label: LOWBODY, length: 0.07020715924581908, volume: 0.14450651769087525,
  height: 0.6506024096385543}
- {id: 2, label: BODY, length: 0.01968888957210685, volume: 0.024059590316573558,
  height: 0.7590361445783133}
- {id: 3, label: LEG_B, length: 0.2504954513919518, volume: 0.24595903165735572, height: 0.2673334848829279}
- {id: 4, label: HEAD_UPARM, length: 0.09098866592167656, volume: 0.16893854748603354,
  height: 0.8969879518072289}
- {id: 5, label: ARM_A, length: 0.11594810322513958, volume: 0.08163873370577282,
  height: 0.714510214772132}
- {id: 6, label: LEG_A, length: 0.25049545139195184, volume: 0.23635009310986965,
  height: 0.26710616049102065}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 5]
- [3, 6]
