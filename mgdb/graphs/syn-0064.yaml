id: syn-0064
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1825784449232971, volume: 0.10952128599187425, height: 0.804272013949433}
- {id: 1, label: LEG_B, length: 0.22796341607938678, volume: 0.2335276452923512, height: 0.41078578578578584}
- {id: 2, label: BODY, length: 0.07973451546324521, volume: 0.1776187952658541, height: 0.6759759759759758}
- {id: 3, label: HEAD, length: 0.0849617420771357, volume: 0.12162162162162163, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.24595956724146426, volume: 0.2527821939586646, height: 0.27187187187187173}
- {id: 5, label: ARM_A, length: 0.17880231421547088, volume: 0.10492845786963435,
  height: 0.804272013949433}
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
