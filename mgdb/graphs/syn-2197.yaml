id: syn-2197
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18633188751084698, volume: 0.11200060418397402,
  height: 0.7001897533206831}
- {id: 1, label: LEG_B, length: 0.21859510475686206, volume: 0.233592628955517, height: 0.27246732026143794}
- {id: 2, label: BODY, length: 0.09439606769548796, volume: 0.18948719885205045, height: 0.6258169934640522}
- {id: 3, label: HEAD, length: 0.08201433279171699, volume: 0.12204516275205801, height: 0.8887867647058825}
- {id: 4, label: LEG_A, length: 0.23211120907774696, volume: 0.23193112302696173,
  height: 0.2657563025210084}
- {id: 5, label: ARM_A, length: 0.18655139816733923, volume: 0.11094328222943887,
  height: 0.6990196078431372}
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
