id: syn-1409
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.21205181894858743, volume: 0.08637012060692519,
  height: 0.8741554054054055}
- {id: 1, label: BODY_LEGS, length: 0.3946467188721422, volume: 0.7193619504603813,
  height: 0.3739442567567568}
- {id: 2, label: HEAD, length: 0.18530282834618644, volume: 0.1089352872519777, height: 0.9486486486486482}
- {id: 3, label: ARM_A, length: 0.20799863383308395, volume: 0.08533264168071586,
  height: 0.8741554054054055}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
