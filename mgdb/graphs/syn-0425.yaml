id: syn-0425
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.17792182822758845, volume: 0.11018395600227575,
  height: 0.8414820473644005}
- {id: 1, label: LEG_B, length: 0.24583255400013754, volume: 0.24938365256969466,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.06616342135509821, volume: 0.170586004172198, height: 0.6632034632034631}
- {id: 3, label: HEAD, length: 0.086730417102409, volume: 0.12184714583728427, height: 0.8888888888888888}
- {id: 4, label: LEG_A, length: 0.24542995108717827, volume: 0.23990138441115116,
  height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.17792182822758845, volume: 0.10809785700739617,
  height: 0.8414820473644005}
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
