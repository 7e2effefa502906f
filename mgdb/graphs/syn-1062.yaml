id: syn-1062
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: UNLABELED, length: 0.027897567675097257, volume: 0.0006983240223463686,
  height: 0.5943661971830987}
- {id: 1, label: ARM_B, length: 0.16798964830024746, volume: 0.10527234636871508,
  height: 0.7410617551462622}
- {id: 2, label: LEG_B, length: 0.22769604271004215, volume: 0.22320181564245806,
  height: 0.2746478873239437}
- {id: 3, label: BODY, length: 0.07889997239983874, volume: 0.20443435754189943, height: 0.6558098591549295}
- {id: 4, label: HEAD, length: 0.08116364354188586, volume: 0.127356843575419, height: 0.8934859154929576}
- {id: 5, label: LEG_A, length: 0.2320355864834638, volume: 0.2319308659217877, height: 0.26190476190476186}
- {id: 6, label: ARM_A, length: 0.18431753888942456, volume: 0.1071054469273743, height: 0.8446680080482898}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
