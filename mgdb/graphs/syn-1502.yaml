id: syn-1502
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.2090200395501072, volume: 0.2464218201458277, height: 0.43524970963995363}
- {id: 1, label: ARM_B, length: 0.19503878254862003, volume: 0.10005401026194977,
  height: 0.8325066137566137}
- {id: 2, label: BODY, length: 0.07608622240436208, volume: 0.1812044288414799, height: 0.6313025210084033}
- {id: 3, label: LEG_A, length: 0.2571094229665194, volume: 0.2572238725357818, height: 0.2415966386554622}
- {id: 4, label: HEAD, length: 0.08392758702326546, volume: 0.11193626789089926, height: 0.832983193277311}
- {id: 5, label: ARM_A, length: 0.17881794550712587, volume: 0.10315960032406157,
  height: 0.7697829131652663}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
