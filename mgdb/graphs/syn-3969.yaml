id: syn-3969
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3840
nodes:
- {id: 0, label: LEG_A, length: 0.17392711472144215, volume: 0.1227584388185654, height: 0.15581395348837213}
- {id: 1, label: BODY_LEGS, length: 0.17421592832571597, volume: 0.4401371308016877,
  height: 0.5236309077269318}
- {id: 2, label: LEG_A, length: 0.15878172102080887, volume: 0.09928797468354429,
  height: 0.1744186046511628}
- {id: 3, label: LEG_B, length: 0.021911860469692918, volume: 0.01160337552742616,
  height: 0.0023255813953488393}
- {id: 4, label: ARM_B, length: 0.19247328592815136, volume: 0.10561708860759493,
  height: 0.835799859055673}
- {id: 5, label: ARM_A, length: 0.2076331553110739, volume: 0.11141877637130801, height: 0.8285714285714285}
- {id: 6, label: HEAD, length: 0.07105693422311497, volume: 0.1091772151898734, height: 0.7898032200357782}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
