id: syn-4559
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 15
nodes:
- {id: 0, label: ARM_B, length: 0.1609862827254497, volume: 0.09861847249978276, height: 0.7634320175438595}
- {id: 1, label: HEAD_UPARM, length: 0.1011365941388447, volume: 0.16474063776175166,
  height: 0.8935758513931888}
- {id: 2, label: LEG_B, length: 0.20887162510797058, volume: 0.1000086888522026, height: 0.10864661654135338}
- {id: 3, label: BODY_LEGS, length: 0.20154036828097469, volume: 0.4708489008601963,
  height: 0.5268796992481203}
- {id: 4, label: ARM_A, length: 0.14855174074290975, volume: 0.10200712485880613,
  height: 0.6934808612440192}
- {id: 5, label: LEG_A, length: 0.09001598278840693, volume: 0.05552176557476757,
  height: 0.21052631578947367}
- {id: 6, label: UNLABELED, length: 0.031843362013043316, volume: 0.0008688852202624033,
  height: 0.07565789473684212}
- {id: 7, label: UNLABELED, length: 0.019418098267034174, volume: 0.0013033278303936047,
  height: 0.11513157894736842}
- {id: 8, label: UNLABELED, length: 0.03763594593536602, volume: 0.006082196541836822,
  height: 0.08771929824561403}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [2, 8]
- [3, 4]
- [3, 5]
- [5, 7]
- [5, 8]
- [6, 8]
- [7, 8]
