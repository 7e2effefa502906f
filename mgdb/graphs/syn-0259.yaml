id: syn-0259
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+squat+arms_raised+upper_arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: squat
  left_arm_pose: arms_raised
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10357523976235568, volume: 0.09011670852415425,
  height: 0.5320069204152249}
- {id: 1, label: LEG_B, length: 0.2638319195007086, volume: 0.26517949475550306, height: 0.2088989441930618}
- {id: 2, label: LOWBODY, length: 0.07176298235946865, volume: 0.1438912690205348,
  height: 0.4926470588235294}
- {id: 3, label: BODY, length: 0.01585277052467986, volume: 0.012409513960703207,
  height: 0.6029411764705882}
- {id: 4, label: HEAD_UPARM, length: 0.09178986655065638, volume: 0.15098241985522237,
  height: 0.7279411764705883}
- {id: 5, label: LEG_A, length: 0.24884363622180594, volume: 0.24686068843256023,
  height: 0.20472136222910212}
- {id: 6, label: ARM_A, length: 0.2043435850803249, volume: 0.09055990545132223, height: 0.8152573529411766}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
