id: syn-2631
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.025842296903514476, volume: 0.0024798512089274647,
  height: 0.8098765432098767}
- {id: 1, label: ARM_B, length: 0.18100001585679074, volume: 0.08948129778879935,
  height: 0.8542413381123058}
- {id: 2, label: BODY, length: 0.014573421344456773, volume: 0.01725563132878694,
  height: 0.8010973936899864}
- {id: 3, label: BODY_LEGS, length: 0.20431074156689952, volume: 0.5470138458359166,
  height: 0.5372427983539094}
- {id: 4, label: HEAD, length: 0.0806232684453972, volume: 0.11520975408142178, height: 0.9128540305010894}
- {id: 5, label: LEG_B, length: 0.1489400325311544, volume: 0.07191568505889648, height: 0.13403880070546736}
- {id: 6, label: LEG_A, length: 0.14253142707137037, volume: 0.06592271130398843,
  height: 0.13271604938271606}
- {id: 7, label: ARM_A, length: 0.20217879628041657, volume: 0.09072122339326308,
  height: 0.7766948234784493}
edges:
- [0, 1]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 5]
- [3, 6]
- [3, 7]
- [5, 6]
