id: syn-4556
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:195
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 195
nodes:
- {id: 0, label: LEG_B, length: 0.22806796464118914, volume: 0.21989748760608352,
  height: 0.4328944328944328}
- {id: 1, label: ARM_B, length: 0.19022782612553407, volume: 0.1270481472145198, height: 0.7757601351351351}
- {id: 2, label: BODY, length: 0.08338361820369683, volume: 0.23300562977901015, height: 0.6489136195018549}
- {id: 3, label: LEG_A, length: 0.2203106736077235, volume: 0.20368036299470632, height: 0.24523360569872196}
- {id: 4, label: HEAD, length: 0.08702789972527841, volume: 0.12158642130913368, height: 0.8910969793322733}
- {id: 5, label: ARM_A, length: 0.19098201769657802, volume: 0.0947819510965465, height: 0.8173628173628172}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
