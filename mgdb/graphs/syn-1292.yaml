id: syn-1292
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
nodes:
- {id: 0, label: ARM_B, length: 0.1831744447314033, volume: 0.0922403175037635, height: 0.8487394957983192}
- {id: 1, label: LEG_B, length: 0.24137807340645334, volume: 0.24565485151224853,
  height: 0.2631857937980387}
- {id: 2, label: BODY, length: 0.08403214974481261, volume: 0.228411112631723, height: 0.6825396825396826}
- {id: 3, label: HEAD, length: 0.07036227531577191, volume: 0.10934720131380866, height: 0.908225108225108}
- {id: 4, label: LEG_A, length: 0.23787861207015562, volume: 0.2349801560147803, height: 0.2631857937980387}
- {id: 5, label: ARM_A, length: 0.18317444473140324, volume: 0.08936636102367593,
  height: 0.8487394957983192}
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
