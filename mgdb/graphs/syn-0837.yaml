id: syn-0837
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17515103481706037, volume: 0.10550139275766017,
  height: 0.7397260273972603}
- {id: 1, label: LEG_B, length: 0.24636280509956435, volume: 0.24077298050139279,
  height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.07923568589380141, volume: 0.20395194986072424, height: 0.6720386784850927}
- {id: 3, label: HEAD, length: 0.08091451017010051, volume: 0.11821030640668524, height: 0.9092465753424657}
- {id: 4, label: LEG_A, length: 0.24318492920241305, volume: 0.2298050139275766, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.17515103481706037, volume: 0.10175835654596099,
  height: 0.7397260273972603}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
