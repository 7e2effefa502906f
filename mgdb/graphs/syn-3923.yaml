id: syn-3923
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2580
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2580
nodes:
- {id: 0, label: LEG_B, length: 0.25765866185950465, volume: 0.26766304347826086,
  height: 0.30936682365253787}
- {id: 1, label: LEG_A, length: 0.24425584873784725, volume: 0.23817934782608696,
  height: 0.4208974358974359}
- {id: 2, label: LOWBODY, length: 0.0622190386369348, volume: 0.14307065217391304,
  height: 0.7185185185185184}
- {id: 3, label: BODY, length: 0.022382099008142423, volume: 0.03152173913043478,
  height: 0.7923076923076923}
- {id: 4, label: ARM_A, length: 0.17479812163411068, volume: 0.10285326086956521,
  height: 0.715099715099715}
- {id: 5, label: ARM_B, length: 0.15464587678179145, volume: 0.09429347826086956,
  height: 0.7840455840455839}
- {id: 6, label: HEAD, length: 0.08404035334166877, volume: 0.12241847826086956, height: 0.9043956043956044}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
