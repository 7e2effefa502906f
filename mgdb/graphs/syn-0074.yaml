id: syn-0074
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: arms_crossed
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arms_crossed
nodes:
- {id: 0, label: LEG_B, length: 0.37334829117668455, volume: 0.24918743228602386,
  height: 0.2567004169148302}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2581464241833055, volume: 0.5119176598049837,
  height: 0.7872683319903304}
- {id: 2, label: LEG_A, length: 0.3685052846400099, volume: 0.23889490790899243, height: 0.2567004169148302}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
