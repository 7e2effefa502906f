id: syn-4395
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1740
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1740
nodes:
- {id: 0, label: LEG_B, length: 0.2523598965819526, volume: 0.24184312158742843, height: 0.25972781291930214}
- {id: 1, label: LOWBODY, length: 0.07970157997874293, volume: 0.19829537887867893,
  height: 0.6756756756756757}
- {id: 2, label: LEG_A, length: 0.24768623872504908, volume: 0.2458383273405247, height: 0.25972781291930214}
- {id: 3, label: BODY, length: 0.016104332828939895, volume: 0.017179384738314023,
  height: 0.7957957957957958}
- {id: 4, label: HEAD, length: 0.08576952084831771, volume: 0.13290717805300306, height: 0.9003378378378378}
- {id: 5, label: ARM_A, length: 0.16680921124618206, volume: 0.09774936742575577,
  height: 0.7815315315315315}
- {id: 6, label: ARM_B, length: 0.15156921979081567, volume: 0.06618724197629511,
  height: 0.7905405405405405}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
