id: syn-3324
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.23832311065912776, volume: 0.21837078325494977,
  height: 0.1999101527403414}
- {id: 1, label: BODY, length: 0.09200985981412016, volume: 0.19590083028508393, height: 0.5141509433962265}
- {id: 2, label: ARM_A, length: 0.21710767265939662, volume: 0.1239621436451257, height: 0.797527158376215}
- {id: 3, label: LEG_A, length: 0.25399252514772186, volume: 0.24978226789757885,
  height: 0.2351130737321022}
- {id: 4, label: HEAD_UPARM, length: 0.05933521474451282, volume: 0.12013005864251293,
  height: 0.6347351547823246}
- {id: 5, label: HEAD_UPARM, length: 0.13923161697512088, volume: 0.09185391627474888,
  height: 0.781006354280368}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [4, 5]
