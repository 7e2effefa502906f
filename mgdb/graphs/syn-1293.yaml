id: syn-1293
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arm_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18986378376254326, volume: 0.1009815785935189, height: 0.6295138888888889}
- {id: 1, label: LEG_B, length: 0.24336103771815867, volume: 0.2410918381067635, height: 0.22517006802721087}
- {id: 2, label: BODY, length: 0.08472248897748703, volume: 0.21890547263681595, height: 0.5839506172839506}
- {id: 3, label: HEAD, length: 0.0709403140699657, volume: 0.11294876966518758, height: 0.777037037037037}
- {id: 4, label: LEG_A, length: 0.2398328276772163, volume: 0.23060373806642465, height: 0.22517006802721087}
- {id: 5, label: ARM_A, length: 0.17127954779462884, volume: 0.0954686029312895, height: 0.8309027777777778}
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
