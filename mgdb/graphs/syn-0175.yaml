id: syn-0175
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24204430847838626, volume: 0.09517561566410981,
  height: 0.8418288538770465}
- {id: 1, label: BODY_LEGS, length: 0.4136631420824076, volume: 0.7071053693984658,
  height: 0.36953528399311525}
- {id: 2, label: HEAD, length: 0.10224824096081973, volume: 0.10415825595478401, height: 0.9029057406094968}
- {id: 3, label: ARM_A, length: 0.2420443084783863, volume: 0.0935607589826403, height: 0.8418288538770465}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
