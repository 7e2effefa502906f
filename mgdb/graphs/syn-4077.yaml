id: syn-4077
topology: ARM+BODY_ARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 02_01:180
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 02_01.bvh
  frame: 180
nodes:
- {id: 0, label: BODY_ARM, length: 0.07499875082571575, volume: 0.1398689516129032,
  height: 0.6137373737373737}
- {id: 1, label: HEAD_BODY_UPARMS, length: 0.15675687593213647, volume: 0.293976814516129,
  height: 0.8462962962962962}
- {id: 2, label: LEG_B, length: 0.30064124127232683, volume: 0.24445564516129029,
  height: 0.28062015503875964}
- {id: 3, label: ARM_A, length: 0.16488018812852276, volume: 0.10408266129032256,
  height: 0.6177777777777779}
- {id: 4, label: LEG_A, length: 0.3027229438412983, volume: 0.21761592741935482, height: 0.24425531914893608}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
