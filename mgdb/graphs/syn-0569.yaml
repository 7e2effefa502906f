id: syn-0569
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.1887810243074886, volume: 0.1007023108291799, height: 0.877450980392157}
- {id: 1, label: LEG_B, length: 0.23031538482733527, volume: 0.22519256909832353,
  height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.08599988973097045, volume: 0.21850928862709562, height: 0.667483660130719}
- {id: 3, label: HEAD, length: 0.0728477796446701, volume: 0.11531490711372906, height: 0.901851851851852}
- {id: 4, label: LEG_A, length: 0.23726295066661404, volume: 0.2407113729043951, height: 0.26697530864197516}
- {id: 5, label: ARM_A, length: 0.1847929708229216, volume: 0.09956955142727685, height: 0.877450980392157}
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
