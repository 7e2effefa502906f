id: syn-1228
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l+upper_arm_on_body_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: upper_arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.030478271842827233, volume: 0.0006984459577440195,
  height: 0.5943661971830987}
- {id: 1, label: ARM_B, length: 0.17954906433104006, volume: 0.09979046621267679,
  height: 0.7416034669555797}
- {id: 2, label: BODY, length: 0.01598294899962621, volume: 0.021564518945346604,
  height: 0.758998435054773}
- {id: 3, label: LEG_B, length: 0.25406975885672284, volume: 0.2404400209533787, height: 0.28169014084507044}
- {id: 4, label: LOWBODY, length: 0.076628244766249, volume: 0.15112624410686223,
  height: 0.6486096063560852}
- {id: 5, label: HEAD_UPARM, length: 0.09154093182271444, volume: 0.16649205517723065,
  height: 0.8873239436619719}
- {id: 6, label: LEG_A, length: 0.258343933342852, volume: 0.2285664396717304, height: 0.2689158205044218}
- {id: 7, label: ARM_A, length: 0.09340684603796812, volume: 0.09132180897503056,
  height: 0.7161189358372457}
edges:
- [0, 1]
- [1, 2]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 7]
