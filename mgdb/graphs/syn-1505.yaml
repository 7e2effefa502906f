id: syn-1505
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+legs_together+t_pose+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: legs_together
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.22614467361911691, volume: 0.08916709248850281,
  height: 0.832342954159592}
- {id: 1, label: BODY_LEGS, length: 0.42911671655436046, volume: 0.7093765968318855,
  height: 0.3704453441295546}
- {id: 2, label: UNLABELED, length: 0.01903037278876957, volume: 0.005237608584568216,
  height: 0.8026315789473684}
- {id: 3, label: HEAD, length: 0.09720683820954185, volume: 0.10104752171691364, height: 0.9078947368421051}
- {id: 4, label: ARM_A, length: 0.2285013988282113, volume: 0.09517118037812979, height: 0.8494582043343653}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
