id: syn-0997
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.18708664539592226, volume: 0.10535089181530254,
  height: 0.7475947934352009}
- {id: 1, label: LEG_B, length: 0.23582259522808904, volume: 0.2700450075012502, height: 0.24561403508771934}
- {id: 2, label: BODY, length: 0.06180155315547284, volume: 0.1420236706117686, height: 0.5891812865497075}
- {id: 3, label: HEAD, length: 0.09675474538149383, volume: 0.12143690615102515, height: 0.8586171310629516}
- {id: 4, label: LEG_A, length: 0.23491077949508943, volume: 0.2565427571261877, height: 0.24561403508771934}
- {id: 5, label: ARM_A, length: 0.1836236813439325, volume: 0.10460076679446574, height: 0.7470288624787774}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
