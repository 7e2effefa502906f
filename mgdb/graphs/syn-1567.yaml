id: syn-1567
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+squat+walk_l+upper_arms_on_body
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: squat
  left_arm_pose: walk_l
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.10712992500657313, volume: 0.09780985564957691,
  height: 0.6293260473588344}
- {id: 1, label: LEG_B, length: 0.2583678913055822, volume: 0.25522648083623695, height: 0.2296383034087952}
- {id: 2, label: LOWBODY, length: 0.07626659034413039, volume: 0.16027874564459932,
  height: 0.5811865729898518}
- {id: 3, label: BODY, length: 0.021275152689761188, volume: 0.01991040318566451,
  height: 0.7131147540983607}
- {id: 4, label: HEAD_UPARM, length: 0.09636726430760317, volume: 0.12879542060726729,
  height: 0.8688524590163935}
- {id: 5, label: LEG_A, length: 0.2660730581882117, volume: 0.2529865604778497, height: 0.2315899037210512}
- {id: 6, label: ARM_A, length: 0.17452011815813814, volume: 0.08499253359880538,
  height: 0.6194379391100702}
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
