id: syn-4109
topology: ARM+ARM_C+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_A, length: 0.11911142766096945, volume: 0.07562492069534323,
  height: 0.7389649923896499}
- {id: 1, label: LOWBODY, length: 0.07447775258002014, volume: 0.029691663494480398,
  height: 0.7060063224446788}
- {id: 2, label: ARM_C, length: 0.18679810629362162, volume: 0.1059510214439792, height: 0.7811368288458511}
- {id: 3, label: UNLABELED, length: 0.012873386050632237, volume: 0.007359472148204543,
  height: 0.771689497716895}
- {id: 4, label: HEAD, length: 0.08497311011593951, volume: 0.10074863595990356, height: 0.9038051750380518}
- {id: 5, label: LEG_A, length: 0.11265926073937971, volume: 0.05709935287400077,
  height: 0.0980533525594809}
- {id: 6, label: BODY_LEGS, length: 0.16405640676605363, volume: 0.4051516305037432,
  height: 0.5821917808219178}
- {id: 7, label: LEG_B, length: 0.038181508159359535, volume: 0.06268240071056973,
  height: 0.35616438356164376}
- {id: 8, label: BODY, length: 0.01417263527438236, volume: 0.011419870574800154,
  height: 0.7838660578386606}
- {id: 9, label: LEG_A, length: 0.11888436571656408, volume: 0.059383326988960795,
  height: 0.10670511896178804}
- {id: 10, label: LEG_B, length: 0.07381204064307767, volume: 0.08488770460601447,
  height: 0.30821917808219185}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 4]
- [2, 8]
- [3, 6]
- [3, 8]
- [4, 8]
- [5, 9]
- [5, 10]
- [6, 7]
- [6, 8]
- [6, 10]
- [7, 10]
- [9, 10]
