id: syn-2950
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2428876676239468, volume: 0.24738961813842483, height: 0.25872788139646097}
- {id: 1, label: ARM_B, length: 0.17090538976312478, volume: 0.08644093078758949,
  height: 0.7366615853658537}
- {id: 2, label: BODY, length: 0.08320407648304409, volume: 0.195554892601432, height: 0.6653116531165312}
- {id: 3, label: LEG_A, length: 0.24132685961997652, volume: 0.24246718377088305,
  height: 0.25872788139646097}
- {id: 4, label: HEAD, length: 0.08479517704786212, volume: 0.11858591885441529, height: 0.8956639566395664}
- {id: 5, label: ARM_A, length: 0.17688082946204564, volume: 0.10956145584725538,
  height: 0.6814921090387375}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
