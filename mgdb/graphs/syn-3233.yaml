id: syn-3233
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1927747072683348, volume: 0.09589566551591869, height: 0.6908505154639175}
- {id: 1, label: HEAD, length: 0.08095916672712329, volume: 0.12075182201764481, height: 0.7625833838690115}
- {id: 2, label: BODY, length: 0.08712113559960682, volume: 0.1851169927119294, height: 0.5879320800485143}
- {id: 3, label: ARM_A, length: 0.17091820439362887, volume: 0.10533179900268509,
  height: 0.8355201499531395}
- {id: 4, label: LEG_B, length: 0.21580817937768415, volume: 0.23728423475258922,
  height: 0.40138951142985213}
- {id: 5, label: LEG_A, length: 0.2524186066336221, volume: 0.25561948599923284, height: 0.23424971363115688}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
