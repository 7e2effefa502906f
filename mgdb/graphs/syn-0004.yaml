id: syn-0004
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17187766640819568, volume: 0.0903041825095057, height: 0.8386824324324325}
- {id: 1, label: LEG_B, length: 0.2517625258426651, volume: 0.2528517110266159, height: 0.2596319723979298}
- {id: 2, label: BODY, length: 0.07949097950366618, volume: 0.21609632446134344, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.07647350577387078, volume: 0.11089987325728769, height: 0.897804054054054}
- {id: 4, label: LEG_A, length: 0.2521897210534503, volume: 0.24065272496831427, height: 0.2596319723979298}
- {id: 5, label: ARM_A, length: 0.168205601418152, volume: 0.08919518377693282, height: 0.8386824324324325}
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
