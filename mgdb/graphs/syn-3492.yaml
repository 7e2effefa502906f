id: syn-3492
topology: ARM*2+BODY+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.18176145760470094, volume: 0.09719549880473442,
  height: 0.7893975903614457}
- {id: 1, label: BODY, length: 0.10414366304979393, volume: 0.03247624045245175, height: 0.8291991495393338}
- {id: 2, label: BODY_LEGS, length: 0.418872868515666, volume: 0.6498746428779663,
  height: 0.36336650951632615}
- {id: 3, label: UNLABELED, length: 0.01891009220418968, volume: 0.001807474782811498,
  height: 0.8032128514056225}
- {id: 4, label: HEAD, length: 0.09455046102094863, volume: 0.12553203894816628, height: 0.9096385542168676}
- {id: 5, label: ARM_A, length: 0.18176145760470094, volume: 0.09311410413386975,
  height: 0.7893975903614457}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
