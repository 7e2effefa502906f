id: syn-2910
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: LEG_B, length: 0.24900572103021376, volume: 0.25594286323419674,
  height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.15365186901118824, volume: 0.10212130902888818,
  height: 0.7698412698412699}
- {id: 2, label: BODY, length: 0.0642836252035683, volume: 0.16586717833919623, height: 0.6916323731138547}
- {id: 3, label: HEAD, length: 0.07537011718655703, volume: 0.11469992538108942, height: 0.9005083514887436}
- {id: 4, label: LOWBODY, length: 0.020073843823786606, volume: 0.02451764204242618,
  height: 0.5751028806584363}
- {id: 5, label: ARM_A, length: 0.20216562757436157, volume: 0.14102974096578189,
  height: 0.7404070737404072}
- {id: 6, label: LEG_A, length: 0.23544919617032445, volume: 0.19582134100842127,
  height: 0.2632905013857395}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
