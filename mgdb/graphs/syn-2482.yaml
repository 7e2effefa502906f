id: syn-2482
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+t_pose+upper_arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.02902103077475309, volume: 0.001436455734482498,
  height: 0.9588744588744588}
- {id: 1, label: ARM_A, length: 0.1777789489944138, volume: 0.10818779768655024, height: 0.8937299259879904}
- {id: 2, label: UNLABELED, length: 0.022765093975767477, volume: 0.0008316322673319724,
  height: 0.9714285714285714}
- {id: 3, label: LEG_B, length: 0.25384495175390054, volume: 0.24986769486656082,
  height: 0.2683982683982684}
- {id: 4, label: HEAD_UPARM, length: 0.09168047527116623, volume: 0.16269751266349133,
  height: 0.9013949013949012}
- {id: 5, label: ARM_A, length: 0.019150130600878532, volume: 0.02812429122249943,
  height: 0.7608225108225107}
- {id: 6, label: BODY, length: 0.07131290754921767, volume: 0.14682089665079004, height: 0.6558441558441558}
- {id: 7, label: LEG_A, length: 0.253418619999474, volume: 0.22741362364859757, height: 0.2683982683982684}
- {id: 8, label: ARM_B, length: 0.08102784108042867, volume: 0.07462009525969608,
  height: 0.7142857142857145}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [5, 6]
- [5, 8]
- [6, 7]
- [6, 8]
