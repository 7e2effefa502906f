id: syn-1767
topology: ARM+ARM_C+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: variant
  name: hands_clasped~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_clasped
  seed: 1
  index: 2
  pose: hands_clasped
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_C, length: 0.15808607608877034, volume: 0.08923020661912599,
  height: 0.8535964912280704}
- {id: 1, label: HEAD_UPARM, length: 0.09763762895290874, volume: 0.16072408118486012,
  height: 0.8877923976608184}
- {id: 2, label: BODY, length: 0.07767929777526, volume: 0.17590053026147376, height: 0.6709064327485379}
- {id: 3, label: LEG_B, length: 0.25592788201876104, volume: 0.2262753702687877, height: 0.2600877192982456}
- {id: 4, label: ARM_A, length: 0.14437538561352098, volume: 0.11546900713110259,
  height: 0.8527711323763953}
- {id: 5, label: LEG_A, length: 0.2355825122787012, volume: 0.2276467361492046, height: 0.3474937343358395}
- {id: 6, label: UNLABELED, length: 0.030711217272077873, volume: 0.004754068385445237,
  height: 0.9271929824561402}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
