id: syn-3769
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.15422733951480688, volume: 0.09352987216279676,
  height: 0.736875}
- {id: 1, label: LEG_B, length: 0.2254518056252021, volume: 0.16971040960083486, height: 0.22794117647058823}
- {id: 2, label: HEAD, length: 0.08372648462403626, volume: 0.1121836681450561, height: 0.9062499999999999}
- {id: 3, label: BODY, length: 0.026377596164313375, volume: 0.02778502478476389,
  height: 0.7877604166666666}
- {id: 4, label: BODY_LEGS, length: 0.11709099453967037, volume: 0.32494129924341253,
  height: 0.6177662037037037}
- {id: 5, label: LEG_A, length: 0.21813181717520924, volume: 0.1647534568223324, height: 0.22142857142857142}
- {id: 6, label: ARM_A, length: 0.17499396235676185, volume: 0.10709626924080355,
  height: 0.7247023809523812}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
