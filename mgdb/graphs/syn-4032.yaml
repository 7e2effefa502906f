id: syn-4032
topology: ARM*2+BODY+BODY_UPARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1230
nodes:
- {id: 0, label: ARM_B, length: 0.17265337276602502, volume: 0.05482456140350877,
  height: 0.9053643724696359}
- {id: 1, label: LEG_B, length: 0.2930692675356812, volume: 0.1919504643962848, height: 0.26973684210526316}
- {id: 2, label: HEAD, length: 0.06442212545681614, volume: 0.09094427244582043, height: 0.8921052631578947}
- {id: 3, label: BODY_UPARM, length: 0.09937649665202426, volume: 0.19569143446852424,
  height: 0.8019568151147098}
- {id: 4, label: LEG_A, length: 0.22878165520823646, volume: 0.1946594427244582, height: 0.40676691729323294}
- {id: 5, label: BODY, length: 0.09392283980945715, volume: 0.217750257997936, height: 0.62531328320802}
- {id: 6, label: ARM_A, length: 0.04777424257175976, volume: 0.054179566563467486,
  height: 0.7012061403508772}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
