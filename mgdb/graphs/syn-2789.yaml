id: syn-2789
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+squat+arms_forward+upper_arms_on_body
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: squat
  left_arm_pose: arms_forward
  right_arm_pose: upper_arms_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.11403746113921391, volume: 0.08855599714664221,
  height: 0.646875}
- {id: 1, label: LEG_B, length: 0.25332275889180483, volume: 0.26485274635687356,
  height: 0.2462635869565217}
- {id: 2, label: BODY, length: 0.07287915946817647, volume: 0.1400183430143687, height: 0.5947916666666667}
- {id: 3, label: HEAD_UPARM, length: 0.09102041577552687, volume: 0.15713848975848363,
  height: 0.8663194444444445}
- {id: 4, label: LEG_A, length: 0.2633533183910255, volume: 0.25608886171405276, height: 0.24524456521739127}
- {id: 5, label: ARM_A, length: 0.2053868863342524, volume: 0.09334556200957912, height: 0.8084935897435898}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
