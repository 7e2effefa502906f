id: syn-1524
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l+rest+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
  left_arm_pose: rest
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19577316845753898, volume: 0.0944678537447329, height: 0.8289411206077874}
- {id: 1, label: LEG_B, length: 0.2627298400477831, volume: 0.2631507407910833, height: 0.26018099547511314}
- {id: 2, label: LOWBODY, length: 0.07170977163569829, volume: 0.17928503466086723,
  height: 0.6672364672364672}
- {id: 3, label: LEG_A, length: 0.21688204340768483, volume: 0.24874269403289384,
  height: 0.4687304565353346}
- {id: 4, label: BODY, length: 0.01596182708924867, volume: 0.011689547369851843,
  height: 0.7806267806267806}
- {id: 5, label: HEAD, length: 0.08501140286028361, volume: 0.11281772461601197, height: 0.8974358974358974}
- {id: 6, label: ARM_A, length: 0.15193194650176237, volume: 0.08984640478455894,
  height: 0.7487179487179486}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
