id: syn-2248
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: kick_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: kick_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.18990273892009593, volume: 0.11270910604799031,
  height: 0.776890756302521}
- {id: 1, label: LEG_B, length: 0.21618222484751823, volume: 0.23404738475512832,
  height: 0.27246732026143794}
- {id: 2, label: BODY, length: 0.09335411217906951, volume: 0.18908485353114826, height: 0.6258169934640522}
- {id: 3, label: HEAD, length: 0.08110904840261103, volume: 0.12186814018620847, height: 0.8887867647058825}
- {id: 4, label: LEG_A, length: 0.22954913673060934, volume: 0.23094391037771553,
  height: 0.2657563025210084}
- {id: 5, label: ARM_A, length: 0.18990273892009588, volume: 0.1113466051018091, height: 0.776890756302521}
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
