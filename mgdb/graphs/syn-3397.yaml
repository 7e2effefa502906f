id: syn-3397
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1945151143195463, volume: 0.11183928462056718, height: 0.8439759036144577}
- {id: 1, label: LEG_B, length: 0.2501186055984264, volume: 0.2728609052489741, height: 0.2725517454433117}
- {id: 2, label: BODY, length: 0.06947623014530367, volume: 0.1491394622404606, height: 0.6749665327978581}
- {id: 3, label: HEAD, length: 0.08664153075437814, volume: 0.12408893244319227, height: 0.8909321496512366}
- {id: 4, label: ARM_A, length: 0.19451511431954632, volume: 0.11343173883750843,
  height: 0.8439759036144577}
- {id: 5, label: LEG_A, length: 0.20473340486279917, volume: 0.22863967660929752,
  height: 0.4576400841461082}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
