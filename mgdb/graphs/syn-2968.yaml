id: syn-2968
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_r~1-1
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: walk_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY_UPARM, length: 0.04913512689087036, volume: 0.10076313254797363,
  height: 0.7397260273972602}
- {id: 1, label: ARM_B, length: 0.17909181645067776, volume: 0.07275690894272802,
  height: 0.7397260273972602}
- {id: 2, label: HEAD_UPARM, length: 0.08438962658244092, volume: 0.14380973549677706,
  height: 0.8972602739726027}
- {id: 3, label: BODY, length: 0.06910633603537714, volume: 0.13595613840112616, height: 0.5958904109589042}
- {id: 4, label: LEG_B, length: 0.2652267973021192, volume: 0.23946062087871378, height: 0.24816820643517043}
- {id: 5, label: LEG_A, length: 0.22391339770444466, volume: 0.22997703193302216,
  height: 0.273972602739726}
- {id: 6, label: ARM_A, length: 0.12913689903407002, volume: 0.07727643179965918,
  height: 0.6284246575342466}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
