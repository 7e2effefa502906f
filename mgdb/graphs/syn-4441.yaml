id: syn-4441
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2850
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2850
nodes:
- {id: 0, label: LEG_A, length: 0.19261428451417986, volume: 0.156004633801004, height: 0.21452991452991446}
- {id: 1, label: LEG_B, length: 0.20989474038143807, volume: 0.16269790191787872,
  height: 0.20885416666666665}
- {id: 2, label: BODY, length: 0.05834048123566854, volume: 0.04569442656712575, height: 0.7728124999999999}
- {id: 3, label: BODY_LEGS, length: 0.11285737562916634, volume: 0.3484360921611533,
  height: 0.6127916666666666}
- {id: 4, label: UNLABELED, length: 0.015381632395240631, volume: 0.008624018535204015,
  height: 0.7968749999999999}
- {id: 5, label: HEAD, length: 0.07598385992766203, volume: 0.1073497232591067, height: 0.9062499999999999}
- {id: 6, label: ARM_B, length: 0.1723634812022375, volume: 0.07890333376238899, height: 0.86796875}
- {id: 7, label: ARM_A, length: 0.16256414471440697, volume: 0.09228986999613849,
  height: 0.8630580357142854}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
