id: syn-2576
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: wave_r~1-0
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: wave_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.1575655031003356, volume: 0.08676033227361296, height: 0.8640552995391705}
- {id: 1, label: BODY, length: 0.022665386620755647, volume: 0.03025330735309199,
  height: 0.7225806451612903}
- {id: 2, label: HEAD, length: 0.07386387925803568, volume: 0.11168085324582093, height: 0.8225806451612903}
- {id: 3, label: LEG_B, length: 0.2514345591152544, volume: 0.23997538713978053, height: 0.26876449504532995}
- {id: 4, label: LOWBODY, length: 0.09207343108011326, volume: 0.15977848425802482,
  height: 0.6281922043010753}
- {id: 5, label: BODY_ARM, length: 0.13834245480065605, volume: 0.15126653676545992,
  height: 0.6553970223325061}
- {id: 6, label: LEG_A, length: 0.2640547860248494, volume: 0.22028509896420875, height: 0.24928991681882728}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
