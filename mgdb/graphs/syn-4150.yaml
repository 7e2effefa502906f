id: syn-4150
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.192048241417004, volume: 0.10950550178973883, height: 0.7557564798071129}
- {id: 1, label: BODY_LEGS, length: 0.13963186759677607, volume: 0.3651067214636086,
  height: 0.5638185654008439}
- {id: 2, label: HEAD, length: 0.08845491305987618, volume: 0.12130452074771311, height: 0.8343178621659635}
- {id: 3, label: LEG_B, length: 0.19082521434969724, volume: 0.16545141190507756,
  height: 0.19669893273765204}
- {id: 4, label: LEG_A, length: 0.19206990097251778, volume: 0.14225109372928543,
  height: 0.21416698631888506}
- {id: 5, label: ARM_A, length: 0.19696986260412871, volume: 0.09638075036457643,
  height: 0.8798148904314684}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
