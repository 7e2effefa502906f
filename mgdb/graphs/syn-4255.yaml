id: syn-4255
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 540
nodes:
- {id: 0, label: ARM_B, length: 0.16685291201354946, volume: 0.10833012450263126,
  height: 0.7197197197197196}
- {id: 1, label: BODY_LEGS, length: 0.15518644037615784, volume: 0.3760749582852009,
  height: 0.6280318780318781}
- {id: 2, label: UNLABELED, length: 0.01862862105290667, volume: 0.009241432422025415,
  height: 0.8123123123123123}
- {id: 3, label: HEAD, length: 0.07585890497636441, volume: 0.11436272622256452, height: 0.9182259182259181}
- {id: 4, label: LEG_B, length: 0.21111236105224107, volume: 0.1559491721216789, height: 0.21071071071071074}
- {id: 5, label: LEG_A, length: 0.20546777969134958, volume: 0.14401232190989605,
  height: 0.2425394144144144}
- {id: 6, label: ARM_A, length: 0.16689298083743098, volume: 0.09202926453600309,
  height: 0.7126126126126124}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
