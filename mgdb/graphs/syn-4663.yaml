id: syn-4663
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:105
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 105
nodes:
- {id: 0, label: HEAD, length: 0.09210192371241903, volume: 0.12561959014574242, height: 0.9024691358024692}
- {id: 1, label: ARM_A, length: 0.1945977203744054, volume: 0.12643338018791153, height: 0.7008101851851852}
- {id: 2, label: BODY_LEGS, length: 0.1615577639655796, volume: 0.41170378042465045,
  height: 0.6043320105820105}
- {id: 3, label: ARM_B, length: 0.17969179532104054, volume: 0.08152696604276097,
  height: 0.8232060185185185}
- {id: 4, label: LEG_A, length: 0.1682146037330427, volume: 0.12717318931715618, height: 0.20169753086419753}
- {id: 5, label: LEG_B, length: 0.16680726888615216, volume: 0.12635939927498707,
  height: 0.21975308641975308}
- {id: 6, label: UNLABELED, length: 0.016898812908916858, volume: 0.00044388547754679295,
  height: 0.701388888888889}
- {id: 7, label: UNLABELED, length: 0.02013011109844374, volume: 0.000739809129244655,
  height: 0.701388888888889}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 6]
- [3, 7]
- [4, 5]
- [6, 7]
