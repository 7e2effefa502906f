id: syn-2706
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.10762603920780424, volume: 0.23788780280492994,
  height: 0.7007678410117435}
- {id: 1, label: LEG_B, length: 0.31489430104297456, volume: 0.2508499787505313, height: 0.2706703482129161}
- {id: 2, label: HEAD_UPARM, length: 0.09359095939560914, volume: 0.1702082447938802,
  height: 0.9024390243902439}
- {id: 3, label: LEG_A, length: 0.2762502970749585, volume: 0.2441563960900978, height: 0.45857118145649534}
- {id: 4, label: ARM_A, length: 0.20763840327865352, volume: 0.096897577560561, height: 0.8536585365853657}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
