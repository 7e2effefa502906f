id: syn-2097
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17028257314656442, volume: 0.1012706383626265, height: 0.5948028673835126}
- {id: 1, label: HEAD, length: 0.08998472334264636, volume: 0.12478125237769154, height: 0.7545751633986928}
- {id: 2, label: BODY, length: 0.07425900151484104, volume: 0.17362854751578785, height: 0.5623015873015873}
- {id: 3, label: ARM_A, length: 0.20368139982806127, volume: 0.12257475462223237,
  height: 0.8319047619047619}
- {id: 4, label: LEG_B, length: 0.2308961510839435, volume: 0.2437038727839915, height: 0.22962962962962966}
- {id: 5, label: LEG_A, length: 0.2308961510839435, volume: 0.23404093433767026, height: 0.22962962962962966}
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
