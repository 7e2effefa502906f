id: syn-0854
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together_a
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2528817539828979, volume: 0.10886990222848583, height: 0.7214611872146119}
- {id: 1, label: BODY_LEGS, length: 0.3813688299104712, volume: 0.6656390381396986,
  height: 0.3771846953235711}
- {id: 2, label: HEAD, length: 0.11286766212373302, volume: 0.11970404298423322, height: 0.896404109589041}
- {id: 3, label: ARM_A, length: 0.25288175398289786, volume: 0.10578701664758212,
  height: 0.7214611872146119}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
