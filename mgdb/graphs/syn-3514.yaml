id: syn-3514
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.17680114992140994, volume: 0.11267437701204247,
  height: 0.6793054571226083}
- {id: 1, label: LEG_B, length: 0.22586293379134142, volume: 0.24061046858232982,
  height: 0.3978705519753432}
- {id: 2, label: BODY, length: 0.06649395400902955, volume: 0.163765351138667, height: 0.6573795180722892}
- {id: 3, label: HEAD, length: 0.09430780413107862, volume: 0.13008227018004057, height: 0.8849397590361445}
- {id: 4, label: LEG_A, length: 0.2385947324610361, volume: 0.24025277214737095, height: 0.2664776754075124}
- {id: 5, label: ARM_A, length: 0.19793942568610437, volume: 0.11261476093954931,
  height: 0.8436746987951808}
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
