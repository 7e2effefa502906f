id: syn-1322
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 0
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.1813553944024041, volume: 0.10822625513313024, height: 0.5464661654135339}
- {id: 1, label: HEAD, length: 0.07301038402609643, volume: 0.1122002914293284, height: 0.731578947368421}
- {id: 2, label: BODY, length: 0.018934384807325434, volume: 0.02450655715988873,
  height: 0.6473684210526316}
- {id: 3, label: LOWBODY, length: 0.08342289283096103, volume: 0.20943171280964368,
  height: 0.5469556243550052}
- {id: 4, label: LEG_B, length: 0.24916003854404759, volume: 0.24996688303086503,
  height: 0.22493467711832785}
- {id: 5, label: ARM_A, length: 0.17121276830861917, volume: 0.07245992846734668,
  height: 0.831578947368421}
- {id: 6, label: LEG_A, length: 0.2229041370805463, volume: 0.22320837196979737, height: 0.21678108314263916}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
