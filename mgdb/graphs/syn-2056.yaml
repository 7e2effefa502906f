id: syn-2056
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together+hands_on_head+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
  left_arm_pose: hands_on_head
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_A, length: 0.25637943552143133, volume: 0.10260020651459682,
  height: 0.7234369006520905}
- {id: 1, label: BODY_LEGS, length: 0.3956399311354679, volume: 0.6762414343377452,
  height: 0.3680932288527225}
- {id: 2, label: HEAD_BODY_ARMS, length: 0.34798063334310086, volume: 0.2211583591476579,
  height: 0.8952329652572043}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
