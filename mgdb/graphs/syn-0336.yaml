id: syn-0336
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l+reach_side_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
  left_arm_pose: reach_side_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.18511747369447237, volume: 0.15384615384615385,
  height: 0.5559999999999999}
- {id: 1, label: LEG_B, length: 0.21750450866751347, volume: 0.18322539883114833,
  height: 0.19733333333333328}
- {id: 2, label: HEAD, length: 0.07580287742581066, volume: 0.10519665139788344, height: 0.7589743589743589}
- {id: 3, label: BODY, length: 0.08925693405464341, volume: 0.20360132680461224, height: 0.5474509803921568}
- {id: 4, label: LOWBODY, length: 0.020741647764073317, volume: 0.02021797504343706,
  height: 0.41999999999999993}
- {id: 5, label: ARM_A, length: 0.17686798369212717, volume: 0.08387300584425841,
  height: 0.8505747126436779}
- {id: 6, label: LEG_A, length: 0.23470857470135947, volume: 0.2500394882325067, height: 0.22317460317460314}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
