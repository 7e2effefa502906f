id: syn-4362
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_A, length: 0.17589123995451858, volume: 0.09901908801696714,
  height: 0.7956140350877192}
- {id: 1, label: HEAD, length: 0.082440299065036, volume: 0.1134676564156946, height: 0.9004934210526315}
- {id: 2, label: BODY, length: 0.08106515442701867, volume: 0.20625662778366918, height: 0.6779057017543859}
- {id: 3, label: ARM_B, length: 0.18075714393451928, volume: 0.09557264050901379,
  height: 0.852796052631579}
- {id: 4, label: LEG_A, length: 0.23471495259300867, volume: 0.23555143160127257,
  height: 0.2715484363081615}
- {id: 5, label: LEG_B, length: 0.24513121002589885, volume: 0.25013255567338283,
  height: 0.2596856725146199}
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
