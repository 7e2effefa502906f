id: syn-4571
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:555
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 555
nodes:
- {id: 0, label: LEG_B, length: 0.0526647306639108, volume: 0.02801461632155908, height: 0.16605392156862744}
- {id: 1, label: BODY_LEGS, length: 0.1290301330886042, volume: 0.0721245867409083,
  height: 0.06228373702422144}
- {id: 2, label: UNLABELED, length: 0.05014403802556014, volume: 0.004611101444231773,
  height: 0.10084033613445377}
- {id: 3, label: ARM_A, length: 0.20543274524179017, volume: 0.11893161649556291,
  height: 0.7835595776772247}
- {id: 4, label: HEAD_UPARM, length: 0.11063085274101511, volume: 0.19018618409605015,
  height: 0.8964052287581701}
- {id: 5, label: BODY_LEGS, length: 0.24185489800226834, volume: 0.43213850704715506,
  height: 0.46294694348327564}
- {id: 6, label: BODY, length: 0.04181998461639394, volume: 0.04254393596659127, height: 0.743464052287582}
- {id: 7, label: UNLABELED, length: 0.02382821385856078, volume: 0.00495910910040021,
  height: 0.12500000000000003}
- {id: 8, label: LEG_A, length: 0.03652482598115823, volume: 0.020010440229685053,
  height: 0.17745098039215687}
- {id: 9, label: LOWARM_A, length: 0.09218410187503118, volume: 0.0836958413085088,
  height: 0.6642156862745099}
- {id: 10, label: UNLABELED, length: 0.015885475905707193, volume: 0.002784061249347486,
  height: 0.13235294117647056}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [0, 8]
- [1, 2]
- [1, 10]
- [2, 10]
- [3, 4]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 8]
- [5, 9]
- [6, 9]
- [7, 8]
- [7, 10]
- [8, 10]
