id: syn-2115
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-0
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.16143024405277775, volume: 0.09528524640109681,
  height: 0.8350919913419911}
- {id: 1, label: LEG_B, length: 0.22970978530016586, volume: 0.23596618173509026,
  height: 0.23394268774703553}
- {id: 2, label: LOWBODY, length: 0.08184868516006348, volume: 0.21204966105567827,
  height: 0.5799910873440284}
- {id: 3, label: LEG_A, length: 0.23703300651228829, volume: 0.22819712087744687,
  height: 0.23493083003952564}
- {id: 4, label: BODY, length: 0.013561294184082138, volume: 0.014319445502323103,
  height: 0.6919191919191919}
- {id: 5, label: HEAD, length: 0.1267445192872854, volume: 0.12095361413664407, height: 0.806159420289855}
- {id: 6, label: ARM_A, length: 0.060926331708043485, volume: 0.0687028715058268,
  height: 0.7517217630853994}
- {id: 7, label: ARM_B, length: 0.08874613379529366, volume: 0.024525858785893827,
  height: 0.9088680926916223}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
