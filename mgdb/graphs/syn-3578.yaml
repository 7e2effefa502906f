id: syn-3578
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_l+walk_l+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_l
  left_arm_pose: walk_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.021545931271467367, volume: 0.0013666072489601903,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.01606608788588605, volume: 0.0008318478906714201,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.18907694099255984, volume: 0.11253713606654785,
  height: 0.792625959292626}
- {id: 3, label: LEG_B, length: 0.22016592432469995, volume: 0.23648247177658946,
  height: 0.27858293075684387}
- {id: 4, label: BODY, length: 0.07019428992017154, volume: 0.17629233511586453, height: 0.6493055555555556}
- {id: 5, label: HEAD, length: 0.0947786678986398, volume: 0.12881758764111706, height: 0.8879142300194933}
- {id: 6, label: LEG_A, length: 0.23718820290411158, volume: 0.2363636363636364, height: 0.2505446623093681}
- {id: 7, label: ARM_A, length: 0.15098395480246396, volume: 0.1073083778966132, height: 0.6915708812260536}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
