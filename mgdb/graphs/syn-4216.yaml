id: syn-4216
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 240
nodes:
- {id: 0, label: UNLABELED, length: 0.023527798180707132, volume: 0.0006601531555320834,
  height: 0.5392156862745098}
- {id: 1, label: ARM_A, length: 0.15870242074429763, volume: 0.07618167414840242,
  height: 0.7171387073347857}
- {id: 2, label: UNLABELED, length: 0.020569670408324952, volume: 0.008185899128597834,
  height: 0.38823529411764707}
- {id: 3, label: LEG_B, length: 0.1323682908274377, volume: 0.07261684710852917, height: 0.17069327731092432}
- {id: 4, label: BODY, length: 0.022877345236837952, volume: 0.03366781093213625,
  height: 0.8308823529411763}
- {id: 5, label: HEAD, length: 0.06657977838867637, volume: 0.10562450488513334, height: 0.9415849673202613}
- {id: 6, label: LEG_A, length: 0.1968009997874386, volume: 0.2076841827303934, height: 0.3770424836601306}
- {id: 7, label: LEG_A, length: 0.08032250446312848, volume: 0.128333773435437, height: 0.47794117647058815}
- {id: 8, label: LOWBODY, length: 0.08515942602946593, volume: 0.2474254026934248,
  height: 0.6918300653594771}
- {id: 9, label: ARM_B, length: 0.1879404653183645, volume: 0.11922365988909425, height: 0.7935234699940581}
- {id: 10, label: UNLABELED, length: 0.025151300615320817, volume: 0.00039609189331925,
  height: 0.6764705882352939}
edges:
- [0, 1]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 7]
- [3, 7]
- [4, 5]
- [4, 8]
- [4, 9]
- [6, 7]
- [6, 8]
- [7, 8]
- [8, 9]
- [9, 10]
