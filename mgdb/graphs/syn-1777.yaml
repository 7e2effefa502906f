id: syn-1777
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-2
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 2
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.19288167770115078, volume: 0.09517439082656474,
  height: 0.8189457601222307}
- {id: 1, label: LEG_A, length: 0.1436096623939383, volume: 0.07663640707118968, height: 0.12637362637362637}
- {id: 2, label: LEG_B, length: 0.13913170339738098, volume: 0.06507405637840422,
  height: 0.13350649350649352}
- {id: 3, label: BODY_LEGS, length: 0.21084315431306389, volume: 0.5248924988055423,
  height: 0.5263157894736841}
- {id: 4, label: HEAD, length: 0.09449839858218159, volume: 0.11600573339703776, height: 0.8953399541634834}
- {id: 5, label: ARM_A, length: 0.21903540361228444, volume: 0.12221691352126136,
  height: 0.8188478188478189}
edges:
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
