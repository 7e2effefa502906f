id: syn-0761
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.15464624592473392, volume: 0.10278884462151396,
  height: 0.7041394335511982}
- {id: 1, label: LOWBODY, length: 0.08008531666494564, volume: 0.16972111553784863,
  height: 0.5817927170868347}
- {id: 2, label: BODY, length: 0.02211646974534241, volume: 0.024245873648264086,
  height: 0.6784313725490196}
- {id: 3, label: HEAD, length: 0.08170832082455459, volume: 0.11235059760956177, height: 0.7761689291101056}
- {id: 4, label: LEG_B, length: 0.26922340979938464, volume: 0.25805350028457597,
  height: 0.226115978306216}
- {id: 5, label: ARM_A, length: 0.16642057516232484, volume: 0.08093340922026182,
  height: 0.8527903469079938}
- {id: 6, label: LEG_A, length: 0.22579966187871395, volume: 0.2519066590779738, height: 0.3895098039215686}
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
