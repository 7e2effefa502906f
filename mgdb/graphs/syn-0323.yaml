id: syn-0323
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+squat+lunge_l+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: squat
  left_arm_pose: lunge_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1912630099198566, volume: 0.09915057915057915, height: 0.796055796055796}
- {id: 1, label: LEG_B, length: 0.24069559664482618, volume: 0.2656370656370657, height: 0.22096908939014195}
- {id: 2, label: BODY, length: 0.07198044801752936, volume: 0.19073359073359075, height: 0.5407407407407406}
- {id: 3, label: HEAD, length: 0.0798079998080786, volume: 0.10610038610038611, height: 0.7925925925925927}
- {id: 4, label: LEG_A, length: 0.2333233598672413, volume: 0.2512741312741313, height: 0.22096908939014195}
- {id: 5, label: ARM_A, length: 0.18292958574246806, volume: 0.0871042471042471, height: 0.7506400409626214}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
