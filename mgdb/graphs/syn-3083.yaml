id: syn-3083
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.21559098597313137, volume: 0.100418410041841, height: 0.7488016582458867}
- {id: 1, label: LEG_B, length: 0.27088540172600345, volume: 0.24290604792696843,
  height: 0.4128896538535093}
- {id: 2, label: BODY_ARM, length: 0.10726454697835947, volume: 0.2406998858881704,
  height: 0.6807228915662652}
- {id: 3, label: HEAD_UPARM, length: 0.1019910641378692, volume: 0.17542791936097374,
  height: 0.8973672467648371}
- {id: 4, label: LEG_A, length: 0.3042680011846365, volume: 0.24054773678204638, height: 0.26189372876119865}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
