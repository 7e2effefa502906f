id: syn-3886
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1440
nodes:
- {id: 0, label: LEG_B, length: 0.23740817015302668, volume: 0.2299845041322314, height: 0.28903654485049846}
- {id: 1, label: LEG_A, length: 0.26049778792589484, volume: 0.22675619834710745,
  height: 0.27954545454545454}
- {id: 2, label: LOWBODY, length: 0.042699755067071306, volume: 0.09452479338842974,
  height: 0.6357142857142857}
- {id: 3, label: ARM_B, length: 0.10733469291440614, volume: 0.08613119834710743,
  height: 0.6563025210084034}
- {id: 4, label: BODY, length: 0.05987714142699614, volume: 0.09142561983471073, height: 0.7428571428571428}
- {id: 5, label: HEAD_UPARM, length: 0.09978984387804322, volume: 0.17858987603305784,
  height: 0.9000000000000002}
- {id: 6, label: ARM_A, length: 0.19239260863456167, volume: 0.09258780991735537,
  height: 0.7372448979591838}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
