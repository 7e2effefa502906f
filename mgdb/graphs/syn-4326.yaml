id: syn-4326
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.15977077926995442, volume: 0.09353068776317468,
  height: 0.7509333333333333}
- {id: 1, label: LEG_B, length: 0.21882202643278578, volume: 0.09365828761005486,
  height: 0.09071895424836601}
- {id: 2, label: HEAD, length: 0.09974929248914328, volume: 0.1371698353961975, height: 0.9057777777777778}
- {id: 3, label: BODY_LEGS, length: 0.24790183915899894, volume: 0.528518565777721,
  height: 0.5334472934472932}
- {id: 4, label: LEG_A, length: 0.09853099237260576, volume: 0.04504274594870486,
  height: 0.17362962962962966}
- {id: 5, label: ARM_A, length: 0.15460842260714863, volume: 0.10042107949470461,
  height: 0.7252173913043478}
- {id: 6, label: UNLABELED, length: 0.02061664766936312, volume: 0.0016587980094423887,
  height: 0.09666666666666666}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 6]
