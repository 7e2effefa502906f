id: syn-2305
topology: BODY+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: legs_together
nodes:
- {id: 0, label: LEG_B, length: 0.2611675033605374, volume: 0.19193742478941034, height: 0.7168831168831169}
- {id: 1, label: BODY, length: 0.09109595243626538, volume: 0.13169374247894103, height: 0.6623376623376624}
- {id: 2, label: HEAD, length: 0.11445625460606104, volume: 0.12387184115523465, height: 0.8888888888888888}
- {id: 3, label: BODY_LEGS, length: 0.27211278623659885, volume: 0.3624398315282792,
  height: 0.24979276043105825}
- {id: 4, label: LEG_A, length: 0.2611675033605374, volume: 0.19005716004813478, height: 0.7168831168831169}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [3, 4]
