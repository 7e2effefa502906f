id: syn-1627
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: LEG_B, length: 0.25007111808276433, volume: 0.24508886810102898,
  height: 0.43524970963995363}
- {id: 1, label: ARM_A, length: 0.23246488293470594, volume: 0.10142990779099291,
  height: 0.8323412698412699}
- {id: 2, label: BODY_ARM, length: 0.10120553950119526, volume: 0.23012160898035544,
  height: 0.630952380952381}
- {id: 3, label: LEG_A, length: 0.3076051512057945, volume: 0.2532406788721101, height: 0.2415966386554622}
- {id: 4, label: HEAD_UPARM, length: 0.10865330827553997, volume: 0.1701189362555125,
  height: 0.8273809523809524}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
