id: syn-4137
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c4
provenance:
  kind: synthetic
  unit: bvh
  name: 05_03:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_03.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_A, length: 0.11724306725148542, volume: 0.07881217892494675,
  height: 0.8718708827404478}
- {id: 1, label: LEG_A, length: 0.1491157735238474, volume: 0.07943866683373012, height: 0.16549789621318373}
- {id: 2, label: LEG_B, length: 0.05161642766171781, volume: 0.08244580879589024,
  height: 0.4353193773483628}
- {id: 3, label: UNLABELED, length: 0.01329366558029049, volume: 0.009647913795263753,
  height: 0.8518518518518519}
- {id: 4, label: HEAD, length: 0.05659431044451175, volume: 0.10938478887357476, height: 0.9476031215161652}
- {id: 5, label: LEG_A, length: 0.05206425685462608, volume: 0.016288685628367373,
  height: 0.327536231884058}
- {id: 6, label: BODY, length: 0.10298094650128599, volume: 0.33166269890991107, height: 0.6664566267590843}
- {id: 7, label: UNLABELED, length: 0.03258981829036081, volume: 0.009397318631750407,
  height: 0.8022774327122153}
- {id: 8, label: LOWARM_A, length: 0.06881500809781835, volume: 0.035208620473624865,
  height: 0.7839889579020014}
- {id: 9, label: LEG_B, length: 0.06185386845557144, volume: 0.09259491291818069,
  height: 0.40616871051653664}
- {id: 10, label: ARM_B, length: 0.09476882563660421, volume: 0.07693271519859668,
  height: 0.8538011695906433}
- {id: 11, label: UNLABELED, length: 0.033133785594259384, volume: 0.005513093597293572,
  height: 0.8538647342995167}
- {id: 12, label: UNLABELED, length: 0.02795903594283898, volume: 0.007517854905400327,
  height: 0.8043478260869565}
- {id: 13, label: UNLABELED, length: 0.03356303525727945, volume: 0.001127678235810049,
  height: 0.8467908902691511}
- {id: 14, label: LEG_A, length: 0.10440817490750266, volume: 0.06402706427765945,
  height: 0.18115942028985507}
edges:
- [0, 3]
- [0, 4]
- [0, 7]
- [0, 11]
- [0, 12]
- [1, 2]
- [1, 5]
- [2, 5]
- [2, 6]
- [2, 9]
- [3, 4]
- [3, 6]
- [3, 8]
- [3, 10]
- [5, 9]
- [5, 14]
- [6, 8]
- [6, 9]
- [6, 10]
- [7, 11]
- [7, 12]
- [8, 10]
- [8, 12]
- [9, 14]
- [10, 12]
- [11, 12]
- [11, 13]
