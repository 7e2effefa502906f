id: syn-0406
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.16101050848940665, volume: 0.10925196850393698,
  height: 0.6970486111111113}
- {id: 1, label: LEG_B, length: 0.2488706423926794, volume: 0.21303587051618544, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.09091402160337717, volume: 0.21872265966754154, height: 0.6610243055555555}
- {id: 3, label: HEAD, length: 0.08272593602078157, volume: 0.12565616797900261, height: 0.9013888888888889}
- {id: 4, label: LEG_A, length: 0.2593400175597932, volume: 0.24103237095363075, height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.15713887393396214, volume: 0.09230096237970252,
  height: 0.7130555555555556}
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
