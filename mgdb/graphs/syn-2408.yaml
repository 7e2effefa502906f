id: syn-2408
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+legs_together+knee_raised_l+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: legs_together
  left_arm_pose: knee_raised_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.2545704483355729, volume: 0.1087400681044268, height: 0.7704354469060352}
- {id: 1, label: BODY_LEGS, length: 0.3808694143700281, volume: 0.6578130911842602,
  height: 0.3529169243454958}
- {id: 2, label: HEAD, length: 0.11941035517178496, volume: 0.12561483163072265, height: 0.8888888888888888}
- {id: 3, label: ARM_A, length: 0.24514978212261412, volume: 0.10783200908059024,
  height: 0.7461248428990365}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
