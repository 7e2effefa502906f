id: syn-2086
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.18905785414393333, volume: 0.11039107829101047,
  height: 0.8477124183006536}
- {id: 1, label: LEG_B, length: 0.2326471548261591, volume: 0.244367417677643, height: 0.22962962962962966}
- {id: 2, label: BODY, length: 0.06826647048689143, volume: 0.17956446386858566, height: 0.5729166666666666}
- {id: 3, label: HEAD, length: 0.08832351157292367, volume: 0.12380378268404793, height: 0.7709876543209875}
- {id: 4, label: LEG_A, length: 0.23264715482615916, volume: 0.23313992916886445,
  height: 0.22962962962962966}
- {id: 5, label: ARM_A, length: 0.18905785414393333, volume: 0.10873332830984855,
  height: 0.8477124183006536}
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
