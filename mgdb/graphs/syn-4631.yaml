id: syn-4631
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1545
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1545
nodes:
- {id: 0, label: ARM_B, length: 0.1714362957370813, volume: 0.10127124696471933, height: 0.7908602150537635}
- {id: 1, label: BODY, length: 0.011702848505223335, volume: 0.009927153263819453,
  height: 0.6666666666666667}
- {id: 2, label: HEAD, length: 0.0992989463241597, volume: 0.1267676046279103, height: 0.8416666666666667}
- {id: 3, label: LEG_B, length: 0.2530762532932367, volume: 0.2653906584773604, height: 0.2551851851851852}
- {id: 4, label: LOWBODY, length: 0.05650635115941577, volume: 0.13705184973575205,
  height: 0.5499999999999999}
- {id: 5, label: ARM_A, length: 0.15590699737099717, volume: 0.08563062419654335,
  height: 0.767816091954023}
- {id: 6, label: LEG_A, length: 0.2520723076098862, volume: 0.27396086273389514, height: 0.23043478260869568}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
