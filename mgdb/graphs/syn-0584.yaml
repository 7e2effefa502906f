id: syn-0584
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.23301784276136264, volume: 0.10936971473672341,
  height: 0.69140625}
- {id: 1, label: LEG_B, length: 0.2753573585324939, volume: 0.2560604352238133, height: 0.2574013157894736}
- {id: 2, label: BODY_ARM, length: 0.1013195277601233, volume: 0.23102942834592402,
  height: 0.6328125}
- {id: 3, label: HEAD_UPARM, length: 0.1126996638511193, volume: 0.17408952531288757,
  height: 0.8749999999999999}
- {id: 4, label: LEG_A, length: 0.2776056070949009, volume: 0.2294508963806517, height: 0.2572408536585365}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
