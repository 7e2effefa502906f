id: syn-1430
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1871753776796959, volume: 0.0918954248366013, height: 0.6465669014084506}
- {id: 1, label: LEG_B, length: 0.24799788827756492, volume: 0.2465359477124183, height: 0.25395785566109835}
- {id: 2, label: BODY, length: 0.08406379682807137, volume: 0.22169934640522876, height: 0.648163490748412}
- {id: 3, label: HEAD, length: 0.08009602877719799, volume: 0.10718954248366012, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.2301248413559411, volume: 0.2350326797385621, height: 0.27710708696624187}
- {id: 5, label: ARM_A, length: 0.17054206708152866, volume: 0.09764705882352942,
  height: 0.6571151044196213}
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
