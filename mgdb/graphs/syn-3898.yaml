id: syn-3898
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1800
nodes:
- {id: 0, label: LEG_B, length: 0.24068213300313238, volume: 0.24951777349131996,
  height: 0.2577408752810932}
- {id: 1, label: LEG_A, length: 0.2346284864173875, volume: 0.24703775144667955, height: 0.25167903852951556}
- {id: 2, label: BODY, length: 0.08516460921180649, volume: 0.20060622761091212, height: 0.6224254742547426}
- {id: 3, label: ARM_B, length: 0.1553903156201446, volume: 0.08514742353265363, height: 0.8184886759581883}
- {id: 4, label: HEAD, length: 0.08674734240960191, volume: 0.12041884816753927, height: 0.8287302725968436}
- {id: 5, label: ARM_A, length: 0.19738711333792713, volume: 0.09727197575089558,
  height: 0.8279616724738676}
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
