id: syn-4457
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 330
nodes:
- {id: 0, label: ARM_B, length: 0.1493751166555736, volume: 0.11875152401853208, height: 0.7065217391304347}
- {id: 1, label: LEG_B, length: 0.18718383788471663, volume: 0.08461350890026823,
  height: 0.148046875}
- {id: 2, label: BODY_LEGS, length: 0.19983355881728904, volume: 0.46391124116069254,
  height: 0.5499999999999998}
- {id: 3, label: UNLABELED, length: 0.013836724211065656, volume: 0.009875640087783468,
  height: 0.7749999999999999}
- {id: 4, label: HEAD_UPARM, length: 0.09734874233399282, volume: 0.14874420872957816,
  height: 0.89375}
- {id: 5, label: LEG_A, length: 0.20079314054120123, volume: 0.09058766154596441,
  height: 0.14545454545454545}
- {id: 6, label: ARM_A, length: 0.1516288795561611, volume: 0.08351621555718117, height: 0.6656249999999999}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
