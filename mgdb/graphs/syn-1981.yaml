id: syn-1981
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.16993849785840115, volume: 0.1046087042336919, height: 0.8372093023255813}
- {id: 1, label: BODY, length: 0.06525862483447237, volume: 0.1441823744202112, height: 0.6001291989664083}
- {id: 2, label: HEAD, length: 0.08284030934828253, volume: 0.12651731964867266, height: 0.7725290697674418}
- {id: 3, label: ARM_A, length: 0.19149303831201056, volume: 0.10174676798578902,
  height: 0.7370801033591731}
- {id: 4, label: BODY_LEGS, length: 0.28594632631608435, volume: 0.3381032270798382,
  height: 0.257152924594785}
- {id: 5, label: LEG_A, length: 0.20452320333074908, volume: 0.1848416066317971, height: 0.3957364341085271}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
