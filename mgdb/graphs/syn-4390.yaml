id: syn-4390
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1320
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1320
nodes:
- {id: 0, label: ARM_A, length: 0.1982108788699738, volume: 0.09756738987508219, height: 0.8446901051105472}
- {id: 1, label: HEAD_UPARM, length: 0.24550642783789342, volume: 0.21696252465483234,
  height: 0.8275411549516593}
- {id: 2, label: BODY, length: 0.1442169791274979, volume: 0.3449046679815911, height: 0.5676318063958513}
- {id: 3, label: LEG_A, length: 0.19656254585650845, volume: 0.1710716633793557, height: 0.2134831460674157}
- {id: 4, label: LEG_B, length: 0.2155031683081265, volume: 0.16949375410913875, height: 0.2191011235955056}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
