id: syn-2050
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_l+hands_on_head+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_l
  left_arm_pose: hands_on_head
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.17183490185246736, volume: 0.10707855586089265,
  height: 0.716972682489924}
- {id: 1, label: LEG_B, length: 0.21594695508559658, volume: 0.23557282289396383,
  height: 0.2858252858252857}
- {id: 2, label: BODY, length: 0.08140802265973478, volume: 0.19529991471619448, height: 0.6496052966641203}
- {id: 3, label: HEAD_UPARM, length: 0.264734424962616, volume: 0.22344357054865918,
  height: 0.8944805194805194}
- {id: 4, label: LEG_A, length: 0.2660756954395852, volume: 0.23860513598028998, height: 0.25043750575665463}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
