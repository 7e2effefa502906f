id: syn-4399
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1860
nodes:
- {id: 0, label: LEG_B, length: 0.26230683258393245, volume: 0.23988127361036157,
  height: 0.2621256038647342}
- {id: 1, label: ARM_B, length: 0.16363431434622763, volume: 0.07973556395035078,
  height: 0.8854666666666668}
- {id: 2, label: BODY, length: 0.09188609507115085, volume: 0.20561252023745277, height: 0.6804575163398695}
- {id: 3, label: LEG_A, length: 0.2543455455234628, volume: 0.24608742579600648, height: 0.2743434343434343}
- {id: 4, label: HEAD, length: 0.0805455282286551, volume: 0.1305990286022666, height: 0.906}
- {id: 5, label: ARM_A, length: 0.14728168424657123, volume: 0.09808418780356179,
  height: 0.790869565217391}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
