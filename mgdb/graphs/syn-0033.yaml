id: syn-0033
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: rest~1-1
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: rest
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.246043975482446, volume: 0.24218749999999997, height: 0.2588383838383838}
- {id: 1, label: BODY, length: 0.08871110298934998, volume: 0.22140625, height: 0.6605902777777778}
- {id: 2, label: LEG_A, length: 0.24365244839875008, volume: 0.23421875, height: 0.27114898989898983}
- {id: 3, label: ARM_B, length: 0.18380630772707077, volume: 0.095, height: 0.7456896551724139}
- {id: 4, label: HEAD, length: 0.0833357939721997, volume: 0.10984374999999999, height: 0.8949652777777777}
- {id: 5, label: ARM_A, length: 0.15445037143018356, volume: 0.09734374999999999,
  height: 0.7054398148148147}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 5]
- [4, 5]
