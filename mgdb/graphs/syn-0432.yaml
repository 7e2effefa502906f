id: syn-0432
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c3
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: UNLABELED, length: 0.021021769899846814, volume: 0.0007656967840735069,
  height: 0.9662921348314608}
- {id: 1, label: UNLABELED, length: 0.029105089240920375, volume: 0.0008750820389411508,
  height: 0.9842696629213484}
- {id: 2, label: ARM_B, length: 0.16608855871432227, volume: 0.09888427040035004,
  height: 0.803370786516854}
- {id: 3, label: LEG_B, length: 0.21150100490714635, volume: 0.22139575585211113,
  height: 0.2145283511889208}
- {id: 4, label: BODY, length: 0.08111624725856612, volume: 0.21089477138481733, height: 0.5396563119629874}
- {id: 5, label: LEG_A, length: 0.2368506166033994, volume: 0.24217895427696348, height: 0.21006350757205658}
- {id: 6, label: HEAD, length: 0.09822500571370484, volume: 0.12502734631371692, height: 0.7264931992903606}
- {id: 7, label: ARM_A, length: 0.07395334265664624, volume: 0.07842922774010064,
  height: 0.6761637239165329}
- {id: 8, label: LOWARM_A, length: 0.08213836500544769, volume: 0.02154889520892584,
  height: 0.8202247191011237}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 7]
- [6, 7]
- [6, 8]
- [7, 8]
