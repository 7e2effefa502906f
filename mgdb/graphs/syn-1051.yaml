id: syn-1051
topology: ARM*2+BODY_LEGS+HEAD+LOWARM/c3
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23089870657644246, volume: 0.13706025774991293,
  height: 0.9108544027898868}
- {id: 1, label: BODY_LEGS, length: 0.34309494578304545, volume: 0.654040404040404,
  height: 0.3720876048462255}
- {id: 2, label: HEAD, length: 0.08971835817382191, volume: 0.06347962382445141, height: 0.8711389961389963}
- {id: 3, label: LOWARM_A, length: 0.11111420975361597, volume: 0.03761755485893417,
  height: 0.9773449920508743}
- {id: 4, label: HEAD, length: 0.10766980832511874, volume: 0.023772204806687562,
  height: 0.9337837837837839}
- {id: 5, label: ARM_A, length: 0.11750397138795543, volume: 0.08402995471960989,
  height: 0.836036036036036}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
