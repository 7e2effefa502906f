id: syn-2547
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16918351656233865, volume: 0.08317678981423503,
  height: 0.8068760611205433}
- {id: 1, label: BODY, length: 0.01039898944406291, volume: 0.01147985806720935, height: 0.7258064516129031}
- {id: 2, label: HEAD, length: 0.09915991643129865, volume: 0.11114589855979962, height: 0.8969144460028049}
- {id: 3, label: LEG_B, length: 0.2167278220560102, volume: 0.27875182634105616, height: 0.2545582047685833}
- {id: 4, label: LOWBODY, length: 0.04805706147030995, volume: 0.0509288248799833,
  height: 0.6209677419354839}
- {id: 5, label: LOWBODY, length: 0.03182777281820215, volume: 0.07534961385931956,
  height: 0.5725806451612903}
- {id: 6, label: LOWBODY, length: 0.019905886628799916, volume: 0.03402212481736589,
  height: 0.6693548387096774}
- {id: 7, label: ARM_A, length: 0.17958250600640158, volume: 0.09256940096013358,
  height: 0.8024193548387096}
- {id: 8, label: LEG_A, length: 0.225156528582576, volume: 0.2625756627008975, height: 0.2545582047685834}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [3, 5]
- [3, 8]
- [4, 5]
- [4, 6]
- [5, 6]
- [5, 8]
- [6, 7]
