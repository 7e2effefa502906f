id: syn-4337
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 870
nodes:
- {id: 0, label: ARM_A, length: 0.1308339677490214, volume: 0.07521578298397039, height: 0.7027027027027027}
- {id: 1, label: BODY_LEGS, length: 0.4618784683627588, volume: 0.6533908754623919,
  height: 0.36028770706190066}
- {id: 2, label: UNLABELED, length: 0.02007026047999826, volume: 0.007398273736128235,
  height: 0.7837837837837838}
- {id: 3, label: HEAD_UPARM, length: 0.11823726003282928, volume: 0.1537607891491985,
  height: 0.8986486486486486}
- {id: 4, label: ARM_B, length: 0.2689800433753923, volume: 0.11023427866831072, height: 0.7310374891020052}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
