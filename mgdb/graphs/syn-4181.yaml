id: syn-4181
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 300
nodes:
- {id: 0, label: UNLABELED, length: 0.027037666018510632, volume: 0.005476890195030724,
  height: 0.7406392694063927}
- {id: 1, label: UNLABELED, length: 0.024837696074010193, volume: 0.009885118888592039,
  height: 0.7477168949771689}
- {id: 2, label: ARM_B, length: 0.1325509558169623, volume: 0.07400480897675661, height: 0.8518959698233075}
- {id: 3, label: LEG_B, length: 0.11987961271783722, volume: 0.06024579214533796,
  height: 0.6320049813200501}
- {id: 4, label: LEG_A, length: 0.0940495847786371, volume: 0.16871493454448303, height: 0.651541095890411}
- {id: 5, label: BODY, length: 0.06766067183309867, volume: 0.027518033662837296,
  height: 0.798735511064278}
- {id: 6, label: HEAD, length: 0.08677923662424332, volume: 0.12062516697835961, height: 0.8972602739726027}
- {id: 7, label: LOWBODY, length: 0.022754217892099263, volume: 0.02564787603526583,
  height: 0.7636986301369861}
- {id: 8, label: ARM_A, length: 0.15910469483256787, volume: 0.1032594175794817, height: 0.7109116674539443}
- {id: 9, label: LOWBODY, length: 0.06030091881219281, volume: 0.13157894736842105,
  height: 0.6643835616438357}
- {id: 10, label: LEG_A, length: 0.20504474459984073, volume: 0.27304301362543415,
  height: 0.29452054794520555}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 6]
- [2, 7]
- [3, 4]
- [4, 9]
- [4, 10]
- [5, 6]
- [5, 7]
- [6, 7]
- [7, 8]
- [7, 9]
- [8, 9]
- [9, 10]
