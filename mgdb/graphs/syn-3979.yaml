id: syn-3979
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:4140
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 4140
nodes:
- {id: 0, label: LEG_B, length: 0.16052881654364431, volume: 0.10097036454235511,
  height: 0.14968652037617555}
- {id: 1, label: BODY_LEGS, length: 0.1870924839345038, volume: 0.4754786257539995,
  height: 0.4999999999999999}
- {id: 2, label: LEG_A, length: 0.16097936830436066, volume: 0.1064778389719381, height: 0.14811912225705326}
- {id: 3, label: ARM_B, length: 0.2129848627357899, volume: 0.09847888801468661, height: 0.8347402597402597}
- {id: 4, label: UNLABELED, length: 0.013222676051916725, volume: 0.0022292158405455022,
  height: 0.7045454545454546}
- {id: 5, label: HEAD, length: 0.08858688649250904, volume: 0.11093627065302912, height: 0.8011363636363635}
- {id: 6, label: ARM_A, length: 0.17660490593727568, volume: 0.10542879622344611,
  height: 0.7950626959247649}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
