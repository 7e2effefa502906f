id: syn-4438
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2760
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2760
nodes:
- {id: 0, label: LEG_B, length: 0.21161972612126706, volume: 0.15538718376781815,
  height: 0.2179012345679012}
- {id: 1, label: ARM_B, length: 0.16837704275351772, volume: 0.07705149608321561,
  height: 0.7576425631981187}
- {id: 2, label: LEG_A, length: 0.20545216236329225, volume: 0.14883780660074483,
  height: 0.21145932257043365}
- {id: 3, label: BODY_LEGS, length: 0.151096477427607, volume: 0.3982278155900861,
  height: 0.6174258549737477}
- {id: 4, label: BODY, length: 0.017293473054101817, volume: 0.015153460896365739,
  height: 0.8134430727023317}
- {id: 5, label: HEAD, length: 0.07239690063143128, volume: 0.09721330422499037, height: 0.9191651969429747}
- {id: 6, label: ARM_A, length: 0.173764217648783, volume: 0.10812893283677927, height: 0.7157750342935527}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
