id: syn-4014
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 690
nodes:
- {id: 0, label: LEG_B, length: 0.13390956580060676, volume: 0.0746007984031936, height: 0.21296296296296302}
- {id: 1, label: LEG_A, length: 0.1414390824295293, volume: 0.09131736526946106, height: 0.21296296296296302}
- {id: 2, label: LEG_A, length: 0.03565246412304894, volume: 0.02682135728542914,
  height: 0.006172839506172835}
- {id: 3, label: BODY_LEGS, length: 0.2088243188783986, volume: 0.5069860279441117,
  height: 0.6885893246187363}
- {id: 4, label: ARM_B, length: 0.20189483505842484, volume: 0.09880239520958083,
  height: 0.7364303959131547}
- {id: 5, label: ARM_A, length: 0.18372651538430249, volume: 0.09431137724550898,
  height: 0.7621742112482853}
- {id: 6, label: HEAD, length: 0.09455321832568894, volume: 0.10716067864271456, height: 0.9422839506172841}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
