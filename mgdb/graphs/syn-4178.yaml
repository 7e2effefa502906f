id: syn-4178
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:210
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 210
nodes:
- {id: 0, label: ARM_B, length: 0.18086442258504418, volume: 0.07960064759848894,
  height: 0.9173768939393938}
- {id: 1, label: HEAD, length: 0.0828020494560659, volume: 0.11130599028602266, height: 0.8901041666666665}
- {id: 2, label: BODY, length: 0.09852369919790392, volume: 0.2352941176470588, height: 0.6410845588235293}
- {id: 3, label: ARM_A, length: 0.1860344020994724, volume: 0.1025364274150027, height: 0.7070312499999998}
- {id: 4, label: LEG_B, length: 0.2358461958102791, volume: 0.25620615218564485, height: 0.30208333333333337}
- {id: 5, label: LEG_A, length: 0.2159292308512345, volume: 0.21505666486778197, height: 0.25044642857142857}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
