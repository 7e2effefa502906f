id: syn-1020
topology: ARM+BODY_ARM+HEAD_UPARMS_BODY+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.28806368854281894, volume: 0.2761334473909324, height: 0.24608819345661456}
- {id: 1, label: HEAD_UPARMS_BODY, length: 0.13427307267749092, volume: 0.20906757912745935,
  height: 0.8421052631578948}
- {id: 2, label: BODY_ARM, length: 0.06608399286734898, volume: 0.1309666381522669,
  height: 0.587719298245614}
- {id: 3, label: LEG_A, length: 0.28750570600445796, volume: 0.27014542343883663,
  height: 0.24561403508771934}
- {id: 4, label: ARM_A, length: 0.22407353990788317, volume: 0.11368691189050471,
  height: 0.7920536635706915}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
