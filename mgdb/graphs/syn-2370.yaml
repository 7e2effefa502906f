id: syn-2370
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+kick_r+arm_raised_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: kick_r
  left_arm_pose: arm_raised_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.26818765119001614, volume: 0.24477522177116226,
  height: 0.7860958485958486}
- {id: 1, label: LEG_B, length: 0.24682470819225863, volume: 0.24131709517365812,
  height: 0.3459794174079889}
- {id: 2, label: LOWBODY, length: 0.0741101729141571, volume: 0.1701247932641708,
  height: 0.5714285714285713}
- {id: 3, label: BODY, length: 0.02140544411175879, volume: 0.02856713276199068, height: 0.6749084249084248}
- {id: 4, label: LEG_A, length: 0.2360051713345943, volume: 0.2356788452864231, height: 0.23154859325072083}
- {id: 5, label: ARM_A, length: 0.1534668522572152, volume: 0.0795369117425951, height: 0.8461538461538461}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
