id: syn-2708
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: lunge_l
nodes:
- {id: 0, label: BODY_ARM, length: 0.09955346973411892, volume: 0.22628898790579247,
  height: 0.6491785903550609}
- {id: 1, label: LEG_B, length: 0.30597656825265745, volume: 0.2374283895607893, height: 0.2652761457109283}
- {id: 2, label: LEG_A, length: 0.2847551724618793, volume: 0.2576914916189264, height: 0.28885135135135137}
- {id: 3, label: HEAD_UPARM, length: 0.10289037259959725, volume: 0.18194356036494802,
  height: 0.8848848848848848}
- {id: 4, label: ARM_A, length: 0.2068244169517471, volume: 0.0966475705495438, height: 0.8313313313313313}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
