id: syn-4484
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1455
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1455
nodes:
- {id: 0, label: LEG_B, length: 0.27403387087855335, volume: 0.20366726296958854,
  height: 0.24497838799898292}
- {id: 1, label: BODY_LEGS, length: 0.14809528246805914, volume: 0.31851520572450803,
  height: 0.6516653953724892}
- {id: 2, label: LEG_A, length: 0.23851576134536276, volume: 0.19516994633273702,
  height: 0.2537573805689748}
- {id: 3, label: HEAD_UPARM, length: 0.11394910796106479, volume: 0.1800536672629696,
  height: 0.891304347826087}
- {id: 4, label: ARM_A, length: 0.22540597734695983, volume: 0.10259391771019678,
  height: 0.7066466766616692}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
