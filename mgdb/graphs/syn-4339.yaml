id: syn-4339
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:930
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 930
nodes:
- {id: 0, label: ARM_A, length: 0.1849687678136855, volume: 0.0938548928479215, height: 0.6889952153110049}
- {id: 1, label: BODY_LEGS, length: 0.5052341494800203, volume: 0.656855151045701,
  height: 0.3820103537532355}
- {id: 2, label: HEAD, length: 0.14354966647415016, volume: 0.15775884327394785, height: 0.9004934210526315}
- {id: 3, label: ARM_B, length: 0.16624741623214398, volume: 0.09153111283242964,
  height: 0.7551169590643275}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
