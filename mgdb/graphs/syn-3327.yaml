id: syn-3327
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: variant
  name: arms_forward~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_forward
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.022512196726813438, volume: 0.0005429864253393666,
  height: 0.6965811965811965}
- {id: 1, label: UNLABELED, length: 0.028045989489131225, volume: 0.0006636500754147813,
  height: 0.6965811965811965}
- {id: 2, label: ARM_A, length: 0.15505201374385139, volume: 0.1102262443438914, height: 0.802920227920228}
- {id: 3, label: LEG_B, length: 0.23597886611865704, volume: 0.23372549019607844,
  height: 0.28330819507290095}
- {id: 4, label: BODY, length: 0.08267559074660208, volume: 0.18401206636500755, height: 0.6864316239316239}
- {id: 5, label: LEG_A, length: 0.23195730186156005, volume: 0.24168929110105583,
  height: 0.29539508110936685}
- {id: 6, label: ARM_A, length: 0.026301392913785183, volume: 0.04404223227752639,
  height: 0.8262108262108262}
- {id: 7, label: HEAD, length: 0.06513176288650391, volume: 0.11873303167420814, height: 0.9339250493096647}
- {id: 8, label: ARM_B, length: 0.15234488551309563, volume: 0.06636500754147813,
  height: 0.8519437551695613}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
