id: syn-4047
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1860
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1860
nodes:
- {id: 0, label: ARM_B, length: 0.17044459351874156, volume: 0.08221967672139494,
  height: 0.8007812499999999}
- {id: 1, label: BODY, length: 0.06360224887329224, volume: 0.1433116965763014, height: 0.5462740384615383}
- {id: 2, label: UNLABELED, length: 0.011386818748008575, volume: 0.006363752068219423,
  height: 0.65625}
- {id: 3, label: HEAD, length: 0.07539577462461543, volume: 0.11251113656611939, height: 0.78125}
- {id: 4, label: LEG_B, length: 0.23885094179427432, volume: 0.250986381570574, height: 0.23038194444444443}
- {id: 5, label: LOWBODY, length: 0.05260342656531824, volume: 0.06223749522718595,
  height: 0.4893465909090909}
- {id: 6, label: ARM_A, length: 0.15572265277558334, volume: 0.09965635738831616,
  height: 0.7604166666666665}
- {id: 7, label: LEG_A, length: 0.23199354310016645, volume: 0.24271350388188875,
  height: 0.24627130681818188}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 6]
- [4, 5]
- [4, 7]
- [5, 7]
