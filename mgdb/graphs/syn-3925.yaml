id: syn-3925
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2640
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2640
nodes:
- {id: 0, label: LEG_B, length: 0.21324070493508576, volume: 0.25816775570076006,
  height: 0.38333333333333325}
- {id: 1, label: LEG_A, length: 0.2536201869171164, volume: 0.24923323109747966, height: 0.3117424242424242}
- {id: 2, label: BODY, length: 0.06980360378670876, volume: 0.17068942525670092, height: 0.7356060606060606}
- {id: 3, label: ARM_A, length: 0.20086241342852318, volume: 0.10814775303373783,
  height: 0.725}
- {id: 4, label: ARM_B, length: 0.16764153476575405, volume: 0.09174556607547674,
  height: 0.7401785714285712}
- {id: 5, label: HEAD, length: 0.09483155616681173, volume: 0.12201626883584478, height: 0.8994444444444446}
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
