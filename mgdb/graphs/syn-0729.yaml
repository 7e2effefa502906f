id: syn-0729
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+squat+squat+wave_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: squat
  left_arm_pose: squat
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.1829735404617833, volume: 0.07856989937914792, height: 0.8327683615819209}
- {id: 1, label: LEG_B, length: 0.2174427805891318, volume: 0.2290730036394776, height: 0.23874092009685238}
- {id: 2, label: BODY, length: 0.023297024157468024, volume: 0.02900877756369085,
  height: 0.6680790960451978}
- {id: 3, label: HEAD, length: 0.08376461564158813, volume: 0.11913937058445728, height: 0.8050847457627118}
- {id: 4, label: LOWBODY, length: 0.06625511028745058, volume: 0.1527510169128666,
  height: 0.5434001027221366}
- {id: 5, label: LEG_A, length: 0.23721096110498677, volume: 0.29073003639477624,
  height: 0.2594524119947849}
- {id: 6, label: ARM_A, length: 0.18905596775759137, volume: 0.10072789552558337,
  height: 0.7433145009416198}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
