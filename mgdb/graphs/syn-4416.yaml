id: syn-4416
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2370
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2370
nodes:
- {id: 0, label: LEG_A, length: 0.2603912332222976, volume: 0.23921101403230077, height: 0.27864864864864863}
- {id: 1, label: LOWBODY, length: 0.05722737065406027, volume: 0.1318506751389992,
  height: 0.6351351351351352}
- {id: 2, label: LOWBODY, length: 0.037757082025505435, volume: 0.03534551231135822,
  height: 0.7027027027027027}
- {id: 3, label: LEG_B, length: 0.2207171649240276, volume: 0.22279586973788723, height: 0.29729729729729726}
- {id: 4, label: ARM_A, length: 0.14401406324742297, volume: 0.08154620068837702,
  height: 0.8505405405405405}
- {id: 5, label: BODY, length: 0.0384851306726762, volume: 0.05705586444267938, height: 0.7508445945945946}
- {id: 6, label: HEAD, length: 0.07720811996468417, volume: 0.12509928514694202, height: 0.9049549549549549}
- {id: 7, label: ARM_B, length: 0.16419983528932564, volume: 0.10709557850145619,
  height: 0.8178088803088802}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [5, 7]
- [6, 7]
