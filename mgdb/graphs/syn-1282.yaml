id: syn-1282
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_A, length: 0.15761803614080608, volume: 0.11964523281596452,
  height: 0.8694474539544963}
- {id: 1, label: LEG_B, length: 0.22963445047373093, volume: 0.22261640798226165,
  height: 0.4703484062268348}
- {id: 2, label: BODY, length: 0.07237987541035637, volume: 0.14208425720620843, height: 0.6971830985915494}
- {id: 3, label: HEAD_UPARM, length: 0.2672318653589942, volume: 0.2417738359201774,
  height: 0.9519289650949173}
- {id: 4, label: LEG_A, length: 0.2731357726161123, volume: 0.273880266075388, height: 0.2966736589751273}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
