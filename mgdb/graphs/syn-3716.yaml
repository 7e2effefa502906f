id: syn-3716
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+walk_r+hands_on_head+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: walk_r
  left_arm_pose: hands_on_head
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.02071802084081611, volume: 0.0013790622376783788,
  height: 0.7024390243902439}
- {id: 1, label: UNLABELED, length: 0.015448742477470152, volume: 0.0008394291881520566,
  height: 0.7103658536585366}
- {id: 2, label: ARM_A, length: 0.18335102622814992, volume: 0.10978534596474399,
  height: 0.7824653922214898}
- {id: 3, label: LEG_B, length: 0.23044264447860252, volume: 0.23995682935603788,
  height: 0.2474892395982783}
- {id: 4, label: BODY, length: 0.06851600219432306, volume: 0.1705240436503178, height: 0.6410060975609757}
- {id: 5, label: HEAD_UPARM, length: 0.27017668967840436, volume: 0.24121597313826598,
  height: 0.8929539295392953}
- {id: 6, label: LEG_A, length: 0.21134687410223393, volume: 0.23629931646480395,
  height: 0.275185577942736}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
