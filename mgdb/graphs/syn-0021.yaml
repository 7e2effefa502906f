id: syn-0021
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: LEG_B, length: 0.2272519573982996, volume: 0.20471349353049909, height: 0.2462462462462462}
- {id: 1, label: ARM_B, length: 0.1862873141581657, volume: 0.14941466420209487, height: 0.7215397215397216}
- {id: 2, label: LOWBODY, length: 0.011909719843694459, volume: 0.010628465804066543,
  height: 0.5540540540540541}
- {id: 3, label: BODY, length: 0.07681468541010004, volume: 0.18607516943930993, height: 0.6764705882352942}
- {id: 4, label: HEAD, length: 0.07188151792677784, volume: 0.10227972889710413, height: 0.9045045045045047}
- {id: 5, label: LOWBODY, length: 0.011909719843694468, volume: 0.010474430067775724,
  height: 0.5540540540540541}
- {id: 6, label: ARM_A, length: 0.1862873141581657, volume: 0.14710412815773258, height: 0.7215397215397216}
- {id: 7, label: LEG_A, length: 0.22765777126110218, volume: 0.18930991990141713,
  height: 0.2462462462462462}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [5, 6]
- [5, 7]
- [6, 7]
