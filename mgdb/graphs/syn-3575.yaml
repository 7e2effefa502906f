id: syn-3575
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+kick_r+walk_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: kick_r
  left_arm_pose: walk_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.18722642041189064, volume: 0.11491699789572128,
  height: 0.6793054571226083}
- {id: 1, label: LEG_B, length: 0.23483340358547722, volume: 0.23725742342763617,
  height: 0.3978705519753432}
- {id: 2, label: BODY, length: 0.06913485659502758, volume: 0.16238017301847088, height: 0.6573795180722892}
- {id: 3, label: HEAD, length: 0.09504594888492628, volume: 0.13408931494037876, height: 0.8849397590361445}
- {id: 4, label: LEG_A, length: 0.24846679884271566, volume: 0.23714051905541264,
  height: 0.2664776754075124}
- {id: 5, label: ARM_A, length: 0.16529257167996247, volume: 0.11421557166238017,
  height: 0.7016064257028113}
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
