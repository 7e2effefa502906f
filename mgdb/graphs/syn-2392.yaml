id: syn-2392
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.19424233187073728, volume: 0.11163557353712443,
  height: 0.7177419354838709}
- {id: 1, label: BODY, length: 0.08349083771557686, volume: 0.1553158013036637, height: 0.6326797385620917}
- {id: 2, label: LEG_B, length: 0.23812460753102602, volume: 0.26178167378437095,
  height: 0.2791467938526761}
- {id: 3, label: HEAD, length: 0.09030332874384159, volume: 0.14669963287630178, height: 0.8814878892733565}
- {id: 4, label: ARM_A, length: 0.158652383909405, volume: 0.10639094927699107, height: 0.6402714932126697}
- {id: 5, label: LEG_A, length: 0.2351865102294133, volume: 0.21817636922154787, height: 0.2489944695827049}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
