id: syn-2075
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+kick_r+hands_on_hips+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: kick_r
  left_arm_pose: hands_on_hips
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.09685151300463131, volume: 0.09066166119192867,
  height: 0.7186147186147186}
- {id: 1, label: LEG_B, length: 0.25050391961352225, volume: 0.24223369310183013,
  height: 0.40531561461794013}
- {id: 2, label: LOWBODY, length: 0.0737629488069146, volume: 0.12519943688409196,
  height: 0.6623376623376623}
- {id: 3, label: BODY, length: 0.021350624122357706, volume: 0.01886438291881746,
  height: 0.7662337662337662}
- {id: 4, label: HEAD_UPARM, length: 0.08497633400024167, volume: 0.1598310652275927,
  height: 0.8961038961038961}
- {id: 5, label: UNLABELED, length: 0.012506906045746969, volume: 0.003660253402158611,
  height: 0.5714285714285714}
- {id: 6, label: ARM_A, length: 0.20554491489504967, volume: 0.1563585171281089, height: 0.7298701298701299}
- {id: 7, label: LEG_A, length: 0.25450283951153585, volume: 0.20319099014547162,
  height: 0.2509939040551285}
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
- [5, 6]
- [5, 7]
- [6, 7]
