id: syn-2876
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+t_pose+arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: t_pose
  left_arm_pose: arm_on_body_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.23832022482256604, volume: 0.09661938786392237,
  height: 0.8933658933658934}
- {id: 1, label: LEG_B, length: 0.28592685367011755, volume: 0.2592513597099286, height: 0.27050264550264547}
- {id: 2, label: BODY_ARM, length: 0.08145012503231595, volume: 0.1975045323664285,
  height: 0.6731150793650794}
- {id: 3, label: HEAD_UPARMS_BODY, length: 0.10837594280488301, volume: 0.1955849418790658,
  height: 0.8867063492063493}
- {id: 4, label: LEG_A, length: 0.2859268536701175, volume: 0.25103977818065476, height: 0.27050264550264547}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
