id: syn-3461
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.16349524215425956, volume: 0.11097590654660501,
  height: 0.5577445652173914}
- {id: 1, label: BODY, length: 0.07010024997648481, volume: 0.1572767096617182, height: 0.5115942028985508}
- {id: 2, label: HEAD, length: 0.0900779634117945, volume: 0.13251399367242636, height: 0.7004830917874396}
- {id: 3, label: ARM_A, length: 0.20124940236643518, volume: 0.10817717206132879,
  height: 0.8092105263157895}
- {id: 4, label: LEG_B, length: 0.24367477809835922, volume: 0.2524945242151375, height: 0.21408317580340264}
- {id: 5, label: LEG_A, length: 0.2314023639926668, volume: 0.23856169384278414, height: 0.2257699275362319}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
