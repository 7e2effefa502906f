id: syn-0412
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16920646162973657, volume: 0.11300639658848612,
  height: 0.6218052738336715}
- {id: 1, label: HEAD, length: 0.08576512345355355, volume: 0.11771967231511614, height: 0.7754901960784315}
- {id: 2, label: BODY, length: 0.0824752498027885, volume: 0.197172034564022, height: 0.5829044117647058}
- {id: 3, label: ARM_A, length: 0.16454284668963146, volume: 0.09336774772752778,
  height: 0.8410714285714286}
- {id: 4, label: LEG_B, length: 0.24724157215597903, volume: 0.24060150375939848,
  height: 0.23704630788485595}
- {id: 5, label: LEG_A, length: 0.2507687462683109, volume: 0.2381326450454494, height: 0.23679599499374207}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
