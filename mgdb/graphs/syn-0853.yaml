id: syn-0853
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: pose
  name: hands_on_hips
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19076256784915807, volume: 0.17484319958759345,
  height: 0.7278262072782622}
- {id: 1, label: LEG_B, length: 0.23558898355644692, volume: 0.20886674112896297,
  height: 0.2567996823506054}
- {id: 2, label: BODY, length: 0.06593971324520745, volume: 0.13059541197697397, height: 0.6715372907153729}
- {id: 3, label: HEAD, length: 0.08156351083631673, volume: 0.12097259214709168, height: 0.9024979854955679}
- {id: 4, label: LEG_A, length: 0.2325613695270542, volume: 0.19932983933327605, height: 0.2567996823506054}
- {id: 5, label: ARM_A, length: 0.19358385498581648, volume: 0.1653922158261019, height: 0.7237442922374431}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
