id: syn-2078
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.24756276066461605, volume: 0.22582133628645257,
  height: 0.41008130081300814}
- {id: 1, label: ARM_A, length: 0.1747000036232794, volume: 0.11941675895164268, height: 0.705079365079365}
- {id: 2, label: BODY, length: 0.08346689093353567, volume: 0.17497231450719822, height: 0.7005555555555555}
- {id: 3, label: LEG_A, length: 0.27738932667396865, volume: 0.2593207825765965, height: 0.2708496732026144}
- {id: 4, label: HEAD_UPARM, length: 0.21688101810460023, volume: 0.22046880767811,
  height: 0.9475783475783478}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
