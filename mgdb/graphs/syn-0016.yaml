id: syn-0016
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_on_body
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_on_body
nodes:
- {id: 0, label: LEG_B, length: 0.38117948051768163, volume: 0.24572811129593228,
  height: 0.2596319723979298}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.23699424672269487, volume: 0.5201875094510813,
  height: 0.7837837837837838}
- {id: 2, label: LEG_A, length: 0.38182627275962355, volume: 0.23408437925298656,
  height: 0.2596319723979298}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
