id: syn-0181
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1831740250405252, volume: 0.10347426332052152, height: 0.8396334478808706}
- {id: 1, label: LEG_B, length: 0.23559603644328295, volume: 0.24854925013188636,
  height: 0.228749270569928}
- {id: 2, label: BODY, length: 0.08049710988237363, volume: 0.19195116436807597, height: 0.5778621812262617}
- {id: 3, label: HEAD, length: 0.0791552339418922, volume: 0.11432662597030674, height: 0.777205040091638}
- {id: 4, label: LEG_A, length: 0.23559603644328295, volume: 0.2388273419247871, height: 0.22855475588406923}
- {id: 5, label: ARM_A, length: 0.18598155824864313, volume: 0.10287135428442236,
  height: 0.8396334478808706}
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
