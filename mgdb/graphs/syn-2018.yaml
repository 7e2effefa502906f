id: syn-2018
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19858528316766763, volume: 0.10642255727432935,
  height: 0.7153811114485272}
- {id: 1, label: HEAD, length: 0.08718895912019836, volume: 0.12179361660466029, height: 0.7800210674157302}
- {id: 2, label: BODY, length: 0.07951655017469016, volume: 0.1906207166634032, height: 0.5904143258426965}
- {id: 3, label: LEG_B, length: 0.2564921482381788, volume: 0.25073428627374195, height: 0.22868473231989425}
- {id: 4, label: ARM_A, length: 0.1572747068242994, volume: 0.08742901899353829, height: 0.8478130016051364}
- {id: 5, label: LEG_A, length: 0.2209423524749657, volume: 0.24299980419032702, height: 0.3949682462139717}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
