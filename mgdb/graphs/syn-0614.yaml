id: syn-0614
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18977883910003598, volume: 0.1313014132039654, height: 0.8797156916347729}
- {id: 1, label: LEG_B, length: 0.2134548460116897, volume: 0.24720523096393165, height: 0.24450721908349027}
- {id: 2, label: LOWBODY, length: 0.056208747318201566, volume: 0.04925121282429867,
  height: 0.5136106831022085}
- {id: 3, label: BODY, length: 0.05812331833691534, volume: 0.11822400337481544, height: 0.5921931176168465}
- {id: 4, label: HEAD, length: 0.07937699228508911, volume: 0.07994094072980383, height: 0.8293785310734465}
- {id: 5, label: LEG_A, length: 0.21327841784803214, volume: 0.25406032482598606,
  height: 0.24980913116506342}
- {id: 6, label: ARM_A, length: 0.189778839100036, volume: 0.12001687407719888, height: 0.8797156916347729}
edges:
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
