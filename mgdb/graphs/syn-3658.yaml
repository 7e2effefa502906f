id: syn-3658
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+hands_on_head
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.09704498485466431, volume: 0.0935020892630049, height: 0.8352941176470586}
- {id: 1, label: UNLABELED, length: 0.02226759563297617, volume: 0.003149034094349906,
  height: 0.9223529411764706}
- {id: 2, label: HEAD_UPARM, length: 0.16484913164161308, volume: 0.14291770120511113,
  height: 0.919934640522876}
- {id: 3, label: LEG_B, length: 0.21304148152907143, volume: 0.24398958396414944,
  height: 0.3885088919288645}
- {id: 4, label: BODY, length: 0.06953384732591163, volume: 0.1691394658753709, height: 0.6477508650519032}
- {id: 5, label: LEG_A, length: 0.22505054032234562, volume: 0.24344455883243507,
  height: 0.2602076124567474}
- {id: 6, label: ARM_A, length: 0.18157838655674768, volume: 0.10313086658995943,
  height: 0.8506535947712418}
- {id: 7, label: UNLABELED, length: 0.01272472847830533, volume: 0.0002422333918730697,
  height: 0.8823529411764706}
- {id: 8, label: UNLABELED, length: 0.013909303658364593, volume: 0.0004844667837461394,
  height: 0.873529411764706}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
