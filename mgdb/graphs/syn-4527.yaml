id: syn-4527
topology: BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:15
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 15
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.23796785684374216, volume: 0.4436116136813991,
  height: 0.8169014084507044}
- {id: 1, label: LEG_B, length: 0.22492699989178722, volume: 0.08994572240889119,
  height: 0.1495124593716143}
- {id: 2, label: BODY_LEGS, length: 0.195376596389187, volume: 0.2959421039028172,
  height: 0.4788732394366197}
- {id: 3, label: LEG_A, length: 0.20860251625088766, volume: 0.0798655983458258, height: 0.20120724346076457}
- {id: 4, label: LOWARM_A, length: 0.133126030624396, volume: 0.09063496166106659,
  height: 0.5995975855130785}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
