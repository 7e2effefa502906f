id: syn-3389
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-1
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 1
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.021515945555311337, volume: 0.0012997140629061607,
  height: 0.605}
- {id: 1, label: UNLABELED, length: 0.038737073696052324, volume: 0.003379256563556018,
  height: 0.575}
- {id: 2, label: ARM_B, length: 0.15584322386457133, volume: 0.09182479854432025,
  height: 0.749074074074074}
- {id: 3, label: BODY, length: 0.024520302759891806, volume: 0.020405510787626722,
  height: 0.8}
- {id: 4, label: HEAD, length: 0.07797354534283907, volume: 0.1308162204315051, height: 0.9125000000000001}
- {id: 5, label: BODY_LEGS, length: 0.15838331237816114, volume: 0.4239017416168443,
  height: 0.5873655913978496}
- {id: 6, label: ARM_A, length: 0.19336579851676744, volume: 0.11931375097478555,
  height: 0.7604729729729728}
- {id: 7, label: LEG_A, length: 0.1579416908249595, volume: 0.10807122433064725, height: 0.19401041666666666}
- {id: 8, label: LEG_B, length: 0.17171910706144605, volume: 0.10098778268780868,
  height: 0.23477011494252872}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
- [5, 8]
- [7, 8]
