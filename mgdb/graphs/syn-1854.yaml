id: syn-1854
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_on_body+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_on_body
  leg_pose: walk_l
nodes:
- {id: 0, label: HEAD_BODY_ARMS, length: 0.2526190634333865, volume: 0.5229136517124939,
  height: 0.7799999999999999}
- {id: 1, label: LEG_B, length: 0.33907210891806827, volume: 0.2397491558128316, height: 0.3}
- {id: 2, label: LEG_A, length: 0.4083088276485452, volume: 0.23733719247467436, height: 0.25730496453900703}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
