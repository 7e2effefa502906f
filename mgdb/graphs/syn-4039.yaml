id: syn-4039
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1440
nodes:
- {id: 0, label: ARM_B, length: 0.19349271713582014, volume: 0.0946439823566478, height: 0.8196248196248197}
- {id: 1, label: LEG_B, length: 0.21389668034643616, volume: 0.17555135475740394,
  height: 0.23270676691729325}
- {id: 2, label: HEAD, length: 0.07664178814211417, volume: 0.10712035286704477, height: 0.8025641025641027}
- {id: 3, label: BODY, length: 0.016320657927735415, volume: 0.014240705734089481,
  height: 0.7015873015873015}
- {id: 4, label: LEG_A, length: 0.21302710109388762, volume: 0.19067422810333967,
  height: 0.24436090225563908}
- {id: 5, label: BODY_LEGS, length: 0.1218993633469091, volume: 0.3227473219911784,
  height: 0.5363636363636365}
- {id: 6, label: ARM_A, length: 0.1647216920070974, volume: 0.09502205419029618, height: 0.669142857142857}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [3, 5]
- [3, 6]
- [4, 5]
- [5, 6]
