id: syn-1919
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l+arms_raised+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16309867844708673, volume: 0.10886365804789618,
  height: 0.6335162322816644}
- {id: 1, label: BODY, length: 0.08938772665125298, volume: 0.19902681041885315, height: 0.5381944444444444}
- {id: 2, label: LEG_B, length: 0.2508996691733738, volume: 0.25512832744967084, height: 0.2227964398507034}
- {id: 3, label: HEAD, length: 0.08345174462122108, volume: 0.11611487453487263, height: 0.7581018518518519}
- {id: 4, label: LEG_A, length: 0.23774759693645467, volume: 0.2251693540692682, height: 0.2328042328042328}
- {id: 5, label: ARM_A, length: 0.17541458417061073, volume: 0.09569697547943898,
  height: 0.8220164609053496}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
