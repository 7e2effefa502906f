id: syn-3267
topology: ARM+BODY+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+lunge_l+hand_on_belly_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: lunge_l
  left_arm_pose: hand_on_belly_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_A, length: 0.23392598190030778, volume: 0.16883512135737655,
  height: 0.7084584584584583}
- {id: 1, label: LEG_B, length: 0.2864886173302619, volume: 0.206269497070684, height: 0.24753823591032892}
- {id: 2, label: BODY, length: 0.01806931841131346, volume: 0.010195541352811383,
  height: 0.5225225225225225}
- {id: 3, label: BODY_ARM, length: 0.09192206016156733, volume: 0.18405234725709504,
  height: 0.6486486486486487}
- {id: 4, label: HEAD_UPARMS_BODY, length: 0.09945518053238069, volume: 0.19219356311344443,
  height: 0.8848848848848848}
- {id: 5, label: LEG_A, length: 0.27013884166416896, volume: 0.2384539298485886, height: 0.2703681942812379}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
