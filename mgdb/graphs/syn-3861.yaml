id: syn-3861
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 600
nodes:
- {id: 0, label: BODY, length: 0.11490260424079868, volume: 0.30942756552353634, height: 0.7166252072968491}
- {id: 1, label: LEG_A, length: 0.22591523872608646, volume: 0.18046681444777676,
  height: 0.26606099935107064}
- {id: 2, label: LEG_B, length: 0.19293919677339394, volume: 0.18646498891641675,
  height: 0.39895118999596607}
- {id: 3, label: ARM_A, length: 0.18258659624929702, volume: 0.11292215412700482,
  height: 0.7672885572139303}
- {id: 4, label: ARM_B, length: 0.19290746321056346, volume: 0.09114617290389881,
  height: 0.7558796924468565}
- {id: 5, label: HEAD, length: 0.09074890079986052, volume: 0.11957230408136654, height: 0.9087064676616913}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [3, 4]
- [3, 5]
- [4, 5]
