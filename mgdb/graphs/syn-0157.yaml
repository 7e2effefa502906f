id: syn-0157
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17494575216430108, volume: 0.09626591841139649,
  height: 0.8605378361475923}
- {id: 1, label: LEG_B, length: 0.22977313899214274, volume: 0.262788689833801, height: 0.27710027100271}
- {id: 2, label: BODY, length: 0.0628917531916622, volume: 0.17569609324411828, height: 0.6897865853658538}
- {id: 3, label: HEAD, length: 0.14401774808461032, volume: 0.11936110511547593, height: 0.930416068866571}
- {id: 4, label: LEG_A, length: 0.22977313899214274, volume: 0.25178070364774446,
  height: 0.27710027100271}
- {id: 5, label: ARM_A, length: 0.158598468575141, volume: 0.09410748974746384, height: 0.8602787456445992}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
