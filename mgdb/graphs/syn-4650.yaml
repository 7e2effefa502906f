id: syn-4650
topology: ARM_C+BODY+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_C, length: 0.1252290652845259, volume: 0.09703422053231939, height: 0.6297258297258296}
- {id: 1, label: HEAD_UPARM, length: 0.1679422538818785, volume: 0.32631178707224334,
  height: 0.8502886002886002}
- {id: 2, label: LOWARM_A, length: 0.0435465357600864, volume: 0.05870722433460076,
  height: 0.6499690785405071}
- {id: 3, label: BODY, length: 0.039224153074471, volume: 0.03954372623574144, height: 0.5779220779220778}
- {id: 4, label: LEG_B, length: 0.33520435848981633, volume: 0.251254752851711, height: 0.2946608946608947}
- {id: 5, label: LEG_A, length: 0.28885363350922194, volume: 0.22714828897338404,
  height: 0.27272727272727276}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
