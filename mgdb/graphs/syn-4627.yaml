id: syn-4627
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2985
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2985
nodes:
- {id: 0, label: LEG_A, length: 0.16199294739412987, volume: 0.11524163568773235,
  height: 0.22959183673469388}
- {id: 1, label: LEG_A, length: 0.030297090298613723, volume: 0.016483131093497933,
  height: 0.02083333333333334}
- {id: 2, label: LEG_B, length: 0.1375005684217892, volume: 0.07666409483060953, height: 0.2589285714285715}
- {id: 3, label: BODY_LEGS, length: 0.17615579551353286, volume: 0.4287016903976994,
  height: 0.7341269841269842}
- {id: 4, label: BODY, length: 0.031440173934460296, volume: 0.03717472118959108,
  height: 0.9726190476190476}
- {id: 5, label: ARM_A, length: 0.1745129816959515, volume: 0.11404923897033037, height: 0.8009920634920634}
- {id: 6, label: ARM_B, length: 0.1712325534303911, volume: 0.08248579645086625, height: 0.7809934318555009}
- {id: 7, label: HEAD, length: 0.09276238200880714, volume: 0.1289191274461668, height: 0.9639550264550264}
- {id: 8, label: UNLABELED, length: 0.024105507302324185, volume: 0.00028056393350634775,
  height: 0.5193452380952381}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 8]
