id: syn-0816
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+lunge_l+hands_on_hips+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: lunge_l
  left_arm_pose: hands_on_hips
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.155935080897168, volume: 0.09692358584187893, height: 0.6771874999999999}
- {id: 1, label: HEAD, length: 0.08677240778489674, volume: 0.11765354504355499, height: 0.8890624999999999}
- {id: 2, label: BODY, length: 0.08456761217795065, volume: 0.18215900319770648, height: 0.6260416666666666}
- {id: 3, label: LEG_B, length: 0.23811319732349084, volume: 0.25063402800749807,
  height: 0.2571957236842105}
- {id: 4, label: ARM_A, length: 0.2069610534395546, volume: 0.16440621898776053, height: 0.6977539062499999}
- {id: 5, label: LEG_A, length: 0.22765064837693916, volume: 0.18822361892160105,
  height: 0.24459134615384612}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
