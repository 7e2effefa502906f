id: syn-1295
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17175785420446446, volume: 0.10597327744301809,
  height: 0.7062062062062062}
- {id: 1, label: LEG_B, length: 0.2380160293579818, volume: 0.2192821587634268, height: 0.27634611355541583}
- {id: 2, label: BODY, length: 0.09555126784209855, volume: 0.2238669111867959, height: 0.6759406465288819}
- {id: 3, label: HEAD, length: 0.07666409072090201, volume: 0.11396384595231858, height: 0.9045045045045045}
- {id: 4, label: LEG_A, length: 0.25810982913734104, volume: 0.24443280062876604,
  height: 0.2608778991757714}
- {id: 5, label: ARM_A, length: 0.1599009287372121, volume: 0.09248100602567462, height: 0.7244208494208495}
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
