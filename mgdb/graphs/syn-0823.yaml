id: syn-0823
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: rest
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1619755332390923, volume: 0.11020600909037247, height: 0.7639446675591254}
- {id: 1, label: LEG_B, length: 0.25551385385114933, volume: 0.25275957735670856,
  height: 0.2680154580586497}
- {id: 2, label: BODY, length: 0.07370001440109109, volume: 0.16232807980638683, height: 0.6754075124025515}
- {id: 3, label: HEAD, length: 0.09171939371439339, volume: 0.12313322708222653, height: 0.8969210174029452}
- {id: 4, label: LEG_A, length: 0.2551156715551815, volume: 0.24337406292426655, height: 0.2680154580586497}
- {id: 5, label: ARM_A, length: 0.1619755332390923, volume: 0.10819904374003894, height: 0.7639446675591254}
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
