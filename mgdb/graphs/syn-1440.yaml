id: syn-1440
topology: ARM*2+BODY+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2465171973480879, volume: 0.09768976897689768, height: 0.8590483056957461}
- {id: 1, label: BODY_LEGS, length: 0.37165783058489754, volume: 0.6991419141914191,
  height: 0.36522315510384445}
- {id: 2, label: BODY, length: 0.014945896838881562, volume: 0.013597359735973598,
  height: 0.7945205479452054}
- {id: 3, label: HEAD, length: 0.13530777471892674, volume: 0.11696369636963695, height: 0.9269406392694064}
- {id: 4, label: ARM_A, length: 0.23157130050920635, volume: 0.07260726072607261,
  height: 0.8630136986301369}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
