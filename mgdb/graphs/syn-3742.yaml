id: syn-3742
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: UNLABELED, length: 0.026818047056582795, volume: 0.002474226804123711,
  height: 0.5802469135802469}
- {id: 1, label: ARM_A, length: 0.13189966934826264, volume: 0.11552282768777615,
  height: 0.7187332259796028}
- {id: 2, label: UNLABELED, length: 0.01631632417240812, volume: 0.0005301914580265096,
  height: 0.6049382716049383}
- {id: 3, label: LEG_B, length: 0.23158860919497204, volume: 0.21307805596465387,
  height: 0.3985596707818931}
- {id: 4, label: BODY, length: 0.08365598723829462, volume: 0.1646539027982327, height: 0.6908738804163641}
- {id: 5, label: HEAD_UPARM, length: 0.24363497914404142, volume: 0.23817378497790867,
  height: 0.9363929146537844}
- {id: 6, label: LEG_A, length: 0.2660863838454383, volume: 0.2655670103092783, height: 0.2790440012662234}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
