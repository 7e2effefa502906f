id: syn-0852
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_head
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18080605862737711, volume: 0.13236176596656665,
  height: 0.9079166666666666}
- {id: 1, label: LEG_B, length: 0.24370241731822503, volume: 0.23694813544792112,
  height: 0.24985507246376804}
- {id: 2, label: BODY, length: 0.07838004678662078, volume: 0.20017145306472353, height: 0.6541176470588236}
- {id: 3, label: HEAD, length: 0.07574656042299018, volume: 0.08126875267895414, height: 0.8791111111111113}
- {id: 4, label: LEG_A, length: 0.2405588582174098, volume: 0.22614659237033863, height: 0.24985507246376804}
- {id: 5, label: ARM_A, length: 0.18080605862737711, volume: 0.12310330047149592,
  height: 0.9079166666666666}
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
