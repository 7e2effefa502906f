id: syn-0445
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: walk_l~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: walk_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.2669841997818457, volume: 0.21674188695465288, height: 0.2851592851592851}
- {id: 1, label: ARM_B, length: 0.1412646473132457, volume: 0.11583924349881797, height: 0.6601731601731602}
- {id: 2, label: LOWBODY, length: 0.08501451314373225, volume: 0.17075005372877713,
  height: 0.6439393939393938}
- {id: 3, label: LEG_A, length: 0.25899593152763645, volume: 0.22888459058671826,
  height: 0.24611973392461198}
- {id: 4, label: BODY, length: 0.03122272858188524, volume: 0.034064044702342575,
  height: 0.7737373737373737}
- {id: 5, label: HEAD_UPARM, length: 0.07397602833400421, volume: 0.1395873629916183,
  height: 0.9083139083139082}
- {id: 6, label: ARM_A, length: 0.14254195131765052, volume: 0.09413281753707285,
  height: 0.6574074074074073}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
