id: syn-1432
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.15940166143707457, volume: 0.09113205111656125,
  height: 0.7761111111111112}
- {id: 1, label: LEG_B, length: 0.2281881455065667, volume: 0.2579062863043759, height: 0.2387596899224806}
- {id: 2, label: LOWBODY, length: 0.06018748401903987, volume: 0.05021298567187298,
  height: 0.5653846153846154}
- {id: 3, label: LOWBODY, length: 0.023104980606005156, volume: 0.03188330966825868,
  height: 0.5}
- {id: 4, label: BODY, length: 0.057215488907979284, volume: 0.12766232089841228,
  height: 0.6263888888888889}
- {id: 5, label: HEAD, length: 0.08108619207973954, volume: 0.10842906931715503, height: 0.8739583333333334}
- {id: 6, label: LEG_A, length: 0.23141438600652037, volume: 0.24486898154124176,
  height: 0.2387596899224806}
- {id: 7, label: ARM_A, length: 0.15940166143707457, volume: 0.0879049954821221, height: 0.7755555555555557}
edges:
- [0, 4]
- [0, 5]
- [0, 7]
- [1, 3]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
