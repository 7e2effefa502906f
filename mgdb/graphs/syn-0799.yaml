id: syn-0799
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.15412895408374944, volume: 0.1030801734682531, height: 0.7438307873090482}
- {id: 1, label: LEG_B, length: 0.24751678765748236, volume: 0.23351495607694875,
  height: 0.25348075348075344}
- {id: 2, label: BODY, length: 0.0786557801828351, volume: 0.2020460358056266, height: 0.6489489489489491}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.275924518012957, volume: 0.23151339931057494,
  height: 0.8901292596944772}
- {id: 4, label: LEG_A, length: 0.24377396006297614, volume: 0.2298454353385967, height: 0.2703801362337948}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
