id: syn-1969
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_l+knee_raised_r+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_l
  left_arm_pose: knee_raised_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.18237955095955175, volume: 0.10386308068459658,
  height: 0.8336917562724013}
- {id: 1, label: LEG_B, length: 0.2713200694451981, volume: 0.2600488997555012, height: 0.22614379084967318}
- {id: 2, label: BODY, length: 0.08547281568745581, volume: 0.17545232273838632, height: 0.5840277777777778}
- {id: 3, label: HEAD, length: 0.0786165107946942, volume: 0.12166259168704158, height: 0.7715277777777777}
- {id: 4, label: LEG_A, length: 0.23133819072499387, volume: 0.2369682151589242, height: 0.38762626262626265}
- {id: 5, label: ARM_A, length: 0.15087286238810638, volume: 0.10200488997555011,
  height: 0.7083333333333333}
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
