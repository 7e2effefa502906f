id: syn-3085
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1856629865944801, volume: 0.10040522287257991, height: 0.7426697530864198}
- {id: 1, label: LEG_B, length: 0.2575202871822627, volume: 0.23900645354945219, height: 0.27195517030032396}
- {id: 2, label: BODY, length: 0.011910293089584256, volume: 0.014708089449197057,
  height: 0.7654320987654322}
- {id: 3, label: HEAD_UPARM, length: 0.08975041740615843, volume: 0.16966831757466605,
  height: 0.888888888888889}
- {id: 4, label: LOWBODY, length: 0.07671181049612942, volume: 0.1481314723097704,
  height: 0.6599794238683129}
- {id: 5, label: ARM_A, length: 0.1105027091530721, volume: 0.08914903196758217, height: 0.7125220458553791}
- {id: 6, label: LEG_A, length: 0.267941496078313, volume: 0.23893141227675221, height: 0.26724279835390946}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
