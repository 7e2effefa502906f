id: syn-3245
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+kick_r+arm_on_body_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: kick_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.19389009886258246, volume: 0.10623123123123124,
  height: 0.7197823552273611}
- {id: 1, label: LEG_B, length: 0.27707517089037953, volume: 0.25472972972972974,
  height: 0.4128896538535093}
- {id: 2, label: BODY_ARM, length: 0.11266810908202304, volume: 0.23881381381381384,
  height: 0.6863242443458043}
- {id: 3, label: HEAD_UPARM, length: 0.10562977156700072, volume: 0.1701951951951952,
  height: 0.8975903614457832}
- {id: 4, label: LEG_A, length: 0.31073684959801423, volume: 0.23003003003003003,
  height: 0.26189372876119865}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
