id: syn-1222
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: kick_r
nodes:
- {id: 0, label: ARM_A, length: 0.2213054030216001, volume: 0.10674606701626523, height: 0.8006828851899275}
- {id: 1, label: LEG_B, length: 0.28130815203699794, volume: 0.2428228601902053, height: 0.28169014084507044}
- {id: 2, label: BODY_ARM, length: 0.10999100957616983, volume: 0.2382899297840192,
  height: 0.6690140845070423}
- {id: 3, label: HEAD_UPARM, length: 0.1013548817563701, volume: 0.18113945427073147,
  height: 0.8873239436619719}
- {id: 4, label: LEG_A, length: 0.286040553608862, volume: 0.23100168873877877, height: 0.2689158205044218}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
