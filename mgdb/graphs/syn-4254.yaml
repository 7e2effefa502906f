id: syn-4254
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:510
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 510
nodes:
- {id: 0, label: ARM_B, length: 0.1620245136176042, volume: 0.11591203104786543, height: 0.7093933463796477}
- {id: 1, label: LEG_B, length: 0.22353104284761896, volume: 0.17826649417852522,
  height: 0.21757990867579913}
- {id: 2, label: LOWBODY, length: 0.1271632283234811, volume: 0.31901681759379036,
  height: 0.6434385546952551}
- {id: 3, label: BODY, length: 0.018055628014049262, volume: 0.015265200517464422,
  height: 0.8097412480974125}
- {id: 4, label: HEAD, length: 0.06576644712525427, volume: 0.11086675291073737, height: 0.9171057253249033}
- {id: 5, label: LEG_A, length: 0.22468085559812861, volume: 0.17800776196636478,
  height: 0.23840422975246334}
- {id: 6, label: ARM_A, length: 0.1524803746413806, volume: 0.08188874514877101, height: 0.7228509033154656}
- {id: 7, label: UNLABELED, length: 0.02629790983248286, volume: 0.0007761966364812418,
  height: 0.5707762557077625}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
