id: syn-0100
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: pose
  name: legs_together
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.2337451543809911, volume: 0.0969773299748111, height: 0.8494582043343653}
- {id: 1, label: BODY_LEGS, length: 0.43920702314557436, volume: 0.7083123425692696,
  height: 0.3771929824561402}
- {id: 2, label: HEAD, length: 0.09330266809244345, volume: 0.09924433249370278, height: 0.9135338345864662}
- {id: 3, label: ARM_A, length: 0.23374515438099105, volume: 0.09546599496221662,
  height: 0.8494582043343653}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
