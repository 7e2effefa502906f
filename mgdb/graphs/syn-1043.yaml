id: syn-1043
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.3117698410382386, volume: 0.20715645826721676, height: 0.7396825396825395}
- {id: 1, label: LEG_B, length: 0.26561959659074985, volume: 0.25404633449698505,
  height: 0.25000000000000006}
- {id: 2, label: BODY, length: 0.08121601377056545, volume: 0.1573310060298318, height: 0.6173469387755103}
- {id: 3, label: HEAD, length: 0.07680197881741244, volume: 0.1398762297683275, height: 0.8826530612244897}
- {id: 4, label: LEG_A, length: 0.26459256978303364, volume: 0.24158997143763883,
  height: 0.25000000000000006}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
