id: syn-0999
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24356728792019838, volume: 0.1087977319039603, height: 0.7988013698630135}
- {id: 1, label: BODY_LEGS, length: 0.39574351523146795, volume: 0.666607601665633,
  height: 0.3771846953235711}
- {id: 2, label: HEAD, length: 0.11712190892813523, volume: 0.11898644458226278, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.24356728792019844, volume: 0.10560822184814388,
  height: 0.7988013698630135}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
