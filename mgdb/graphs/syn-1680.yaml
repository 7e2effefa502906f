id: syn-1680
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23729197872735133, volume: 0.2387088542995662, height: 0.420237310481213}
- {id: 1, label: ARM_A, length: 0.1732851966317392, volume: 0.11533554478183211, height: 0.7413127413127414}
- {id: 2, label: BODY, length: 0.08713422239052789, volume: 0.21038530237305436, height: 0.7094594594594595}
- {id: 3, label: LEG_A, length: 0.2579990755502995, volume: 0.23347792804286807, height: 0.26756756756756755}
- {id: 4, label: HEAD_UPARM, length: 0.24428952670008217, volume: 0.20209237050267928,
  height: 0.9569453174104335}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
