id: syn-4057
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2160
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2160
nodes:
- {id: 0, label: LEG_A, length: 0.23153735369275188, volume: 0.24884496919917864,
  height: 0.2388196480938416}
- {id: 1, label: ARM_B, length: 0.1743100267981429, volume: 0.09484086242299794, height: 0.8089717741935483}
- {id: 2, label: BODY, length: 0.06417076116062799, volume: 0.1679928131416838, height: 0.5800248138957816}
- {id: 3, label: LEG_A, length: 0.0672926843785953, volume: 0.0781570841889117, height: 0.3715880893300249}
- {id: 4, label: UNLABELED, length: 0.0120621850557043, volume: 0.008726899383983574,
  height: 0.6935483870967741}
- {id: 5, label: HEAD, length: 0.08580836006464412, volume: 0.1228182751540041, height: 0.8467741935483871}
- {id: 6, label: LEG_B, length: 0.2354226651481582, volume: 0.19622689938398358, height: 0.23955278592375367}
- {id: 7, label: ARM_A, length: 0.12939596370137543, volume: 0.08239219712525668,
  height: 0.8078541374474054}
edges:
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
