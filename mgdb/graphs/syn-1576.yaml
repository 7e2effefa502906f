id: syn-1576
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.16795567759388808, volume: 0.09793267956533262,
  height: 0.7318913480885312}
- {id: 1, label: LEG_B, length: 0.2544822841784035, volume: 0.252716671084018, height: 0.25395785566109835}
- {id: 2, label: BODY, length: 0.08769589995462324, volume: 0.21176782401272196, height: 0.648163490748412}
- {id: 3, label: HEAD, length: 0.07865531330360423, volume: 0.10853432282003711, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.23614191105090343, volume: 0.23164590511529284,
  height: 0.27710708696624187}
- {id: 5, label: ARM_A, length: 0.17506891391857757, volume: 0.0974025974025974, height: 0.6571151044196213}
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
