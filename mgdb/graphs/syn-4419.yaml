id: syn-4419
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2190
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2190
nodes:
- {id: 0, label: BODY_LEGS, length: 0.12979481023995323, volume: 0.3660518508964272,
  height: 0.6575438596491229}
- {id: 1, label: LEG_A, length: 0.23883786013551486, volume: 0.16432348768218755,
  height: 0.22732135216089003}
- {id: 2, label: LEG_B, length: 0.22074542230340893, volume: 0.16419450535276667,
  height: 0.23762932973459283}
- {id: 3, label: ARM_A, length: 0.1419807436925524, volume: 0.07584160969947117, height: 0.9130434782608696}
- {id: 4, label: BODY, length: 0.019364649743151732, volume: 0.019089384754288664,
  height: 0.8355263157894737}
- {id: 5, label: HEAD, length: 0.07629627277402884, volume: 0.10370179285437896, height: 0.9276315789473684}
- {id: 6, label: ARM_B, length: 0.17298024111138993, volume: 0.10679736876047982,
  height: 0.7690562613430129}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
