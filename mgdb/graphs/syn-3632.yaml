id: syn-3632
topology: ARM+BODY_LEGS+HEAD_UPARM+LEG+LOWARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_A, length: 0.23544580626716, volume: 0.2130815058942832, height: 0.4745212593313858}
- {id: 1, label: BODY_LEGS, length: 0.3170142914046624, volume: 0.34281911522372926,
  height: 0.3042577675489067}
- {id: 2, label: HEAD_UPARM, length: 0.12408164516949202, volume: 0.21910254785143873,
  height: 0.879746835443038}
- {id: 3, label: LOWARM_A, length: 0.05993274670394901, volume: 0.10337178349600712,
  height: 0.6962025316455696}
- {id: 4, label: ARM_A, length: 0.19877617183302917, volume: 0.11750538724806694,
  height: 0.856664184661206}
- {id: 5, label: UNLABELED, length: 0.023417239797178278, volume: 0.0008239320572949678,
  height: 0.8639240506329112}
- {id: 6, label: UNLABELED, length: 0.04133209882452912, volume: 0.003295728229179871,
  height: 0.8553345388788426}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
