id: syn-1858
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.1905173521074028, volume: 0.07596954134938906, height: 0.6529112492933861}
- {id: 1, label: BODY, length: 0.028774282142202734, volume: 0.04374003895873915,
  height: 0.721311475409836}
- {id: 2, label: HEAD_UPARM, length: 0.08819933479215528, volume: 0.13688684257127678,
  height: 0.8770491803278689}
- {id: 3, label: LEG_B, length: 0.2587002454195187, volume: 0.2681955020364795, height: 0.25243236038917766}
- {id: 4, label: LOWBODY, length: 0.06575886153891623, volume: 0.12378253940145209,
  height: 0.58932324506095}
- {id: 5, label: LEG_A, length: 0.2508360448013525, volume: 0.25429431556578713, height: 0.24163667866186864}
- {id: 6, label: ARM_A, length: 0.11721387919845175, volume: 0.09713122011687621,
  height: 0.6333045729076792}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
