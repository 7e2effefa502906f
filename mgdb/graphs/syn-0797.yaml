id: syn-0797
topology: ARM+BODY+HEAD_BODY_ARMS+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+t_pose+hands_on_head+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: t_pose
  left_arm_pose: hands_on_head
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_A, length: 0.16397254587574317, volume: 0.10942350332594238,
  height: 0.8219572368421053}
- {id: 1, label: LEG_B, length: 0.25107591687395203, volume: 0.243569844789357, height: 0.26511758118700995}
- {id: 2, label: BODY, length: 0.0737818587286863, volume: 0.18514412416851445, height: 0.6521381578947368}
- {id: 3, label: HEAD_BODY_ARMS, length: 0.2565118863727871, volume: 0.2288248337028825,
  height: 0.8891812865497076}
- {id: 4, label: LEG_A, length: 0.25465779214883144, volume: 0.23303769401330376,
  height: 0.2648376259798431}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
