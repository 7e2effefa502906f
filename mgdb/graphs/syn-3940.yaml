id: syn-3940
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2970
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2970
nodes:
- {id: 0, label: BODY_LEGS, length: 0.29470907693511067, volume: 0.196930313157569,
  height: 0.20823045267489718}
- {id: 1, label: BODY_LEGS, length: 0.20666385034714171, volume: 0.4819903453397698,
  height: 0.6889263000374112}
- {id: 2, label: LOWBODY, length: 0.02176564838435734, volume: 0.020423319717786857,
  height: 0.9207818930041152}
- {id: 3, label: ARM_A, length: 0.17904007753436382, volume: 0.09877460081693279,
  height: 0.7652034750800183}
- {id: 4, label: ARM_B, length: 0.16807066623154146, volume: 0.07872261418492388,
  height: 0.7631766381766382}
- {id: 5, label: BODY, length: 0.05159042067537129, volume: 0.0207946528035648, height: 0.8784722222222223}
- {id: 6, label: HEAD, length: 0.07816025989211367, volume: 0.10236415397945291, height: 0.971560846560847}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [2, 6]
- [4, 5]
- [4, 6]
- [5, 6]
