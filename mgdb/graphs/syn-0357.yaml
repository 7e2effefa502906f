id: syn-0357
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+lunge_l+upper_arm_on_body_l+hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: lunge_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.200477497563418, volume: 0.13469261662032747, height: 0.6811965811965812}
- {id: 1, label: LEG_B, length: 0.24227090170546212, volume: 0.1946246524559778, height: 0.23461538461538461}
- {id: 2, label: LOWBODY, length: 0.017608965006039767, volume: 0.010812480691998765,
  height: 0.49401709401709404}
- {id: 3, label: HEAD_UPARM, length: 0.08068685542200782, volume: 0.13685511275872722,
  height: 0.8916239316239315}
- {id: 4, label: LOWBODY, length: 0.07868221963645938, volume: 0.16357738646895276,
  height: 0.6227106227106227}
- {id: 5, label: BODY, length: 0.020452816530090567, volume: 0.025486561631139947,
  height: 0.752136752136752}
- {id: 6, label: LEG_A, length: 0.25870220183550335, volume: 0.23880135928328702,
  height: 0.2576312576312575}
- {id: 7, label: ARM_A, length: 0.10111854230101898, volume: 0.09514983008958913,
  height: 0.6681749622926092}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
