id: syn-4482
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1095
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1095
nodes:
- {id: 0, label: BODY_LEGS, length: 0.10185576815067537, volume: 0.3574269410340654,
  height: 0.7100340136054422}
- {id: 1, label: BODY_LEGS, length: 0.42855995110652734, volume: 0.29776932388033894,
  height: 0.2518007202881153}
- {id: 2, label: ARM_B, length: 0.19341584935733347, volume: 0.10461698080581014,
  height: 0.7400891391039172}
- {id: 3, label: BODY, length: 0.017951207567144477, volume: 0.025505792841085947,
  height: 0.8412698412698413}
- {id: 4, label: HEAD, length: 0.08991697344189728, volume: 0.128047726093723, height: 0.9319727891156461}
- {id: 5, label: ARM_A, length: 0.1683002503764221, volume: 0.08663323534497666, height: 0.7420408163265305}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
