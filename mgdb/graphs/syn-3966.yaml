id: syn-3966
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3870
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3870
nodes:
- {id: 0, label: LEG_B, length: 0.23272335382415194, volume: 0.24466784404292896,
  height: 0.258514492753623}
- {id: 1, label: LEG_A, length: 0.2408355992114393, volume: 0.24195082189919848, height: 0.24628623188405785}
- {id: 2, label: BODY, length: 0.07605889408203328, volume: 0.18407825023773944, height: 0.6128205128205128}
- {id: 3, label: ARM_B, length: 0.16934623706199117, volume: 0.10732237467735362,
  height: 0.8064655172413793}
- {id: 4, label: ARM_A, length: 0.1872064261679931, volume: 0.09808449938867002, height: 0.830078125}
- {id: 5, label: HEAD, length: 0.09382948965239135, volume: 0.12389620975410949, height: 0.8054687499999998}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
