id: syn-2285
topology: ARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.2024837321687636, volume: 0.11297392909328616, height: 0.7374847374847374}
- {id: 1, label: LOWARM_A, length: 0.09200441087893685, volume: 0.1956471583480735,
  height: 0.6666666666666665}
- {id: 2, label: LEG_B, length: 0.29822749402038806, volume: 0.2495577943551488, height: 0.40394790394790386}
- {id: 3, label: HEAD_UPARM, length: 0.1186965126131085, volume: 0.2005690994385911,
  height: 0.8843904633378318}
- {id: 4, label: LEG_A, length: 0.28858785031880296, volume: 0.2412520187649004, height: 0.2701400254591743}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
