id: syn-2266
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2665576811495594, volume: 0.26284032376747607, height: 0.27204253433761627}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.1359013380954114, volume: 0.21265636497424578,
  height: 0.844262295081967}
- {id: 2, label: BODY_ARM, length: 0.07247588295527807, volume: 0.12700515084621045,
  height: 0.5901639344262295}
- {id: 3, label: LEG_A, length: 0.2823935805091829, volume: 0.28388520971302433, height: 0.27825711820534943}
- {id: 4, label: ARM_A, length: 0.2426715172905682, volume: 0.11361295069904342, height: 0.7971896955503514}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
