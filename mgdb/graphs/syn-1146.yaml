id: syn-1146
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.19275143108948584, volume: 0.11433772538141472,
  height: 0.7293762575452716}
- {id: 1, label: LEG_B, length: 0.2420976489035395, volume: 0.24375866851595007, height: 0.2622401073105297}
- {id: 2, label: BODY, length: 0.08569058751036922, volume: 0.17770457697642164, height: 0.6558098591549295}
- {id: 3, label: HEAD, length: 0.08524956022573603, volume: 0.14303051317614424, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.2380157313868913, volume: 0.21679958391123444, height: 0.2746478873239437}
- {id: 5, label: ARM_A, length: 0.1561950408839782, volume: 0.10436893203883496, height: 0.6687323943661972}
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
