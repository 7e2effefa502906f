id: syn-4110
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:840
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 840
nodes:
- {id: 0, label: ARM_B, length: 0.1816481515372284, volume: 0.0894700619408121, height: 0.7707207207207206}
- {id: 1, label: LEG_B, length: 0.2268252004990931, volume: 0.24074328974535444, height: 0.25780431594385067}
- {id: 2, label: BODY, length: 0.08850515773900103, volume: 0.21417756366139024, height: 0.6556869369369368}
- {id: 3, label: HEAD, length: 0.08084881347903243, volume: 0.11975223675154852, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.18155653742619893, volume: 0.09800412938747419,
  height: 0.8517872711421096}
- {id: 5, label: LEG_A, length: 0.24061613931944625, volume: 0.23785271851342052,
  height: 0.2877107877107875}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
