id: syn-2024
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+knee_raised_r+arm_on_body_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: knee_raised_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_A, length: 0.2289836957847248, volume: 0.10734187115065011, height: 0.8324618736383443}
- {id: 1, label: LEG_B, length: 0.2675555719794985, volume: 0.24352331606217617, height: 0.4109625668449198}
- {id: 2, label: HEAD_UPARM, length: 0.09193902077710571, volume: 0.16678072147815035,
  height: 0.817156862745098}
- {id: 3, label: BODY_ARM, length: 0.10514377707937352, volume: 0.232965099227686,
  height: 0.623760092272203}
- {id: 4, label: LEG_A, length: 0.30637793437929745, volume: 0.24938899208133736,
  height: 0.23898500576701268}
edges:
- [0, 2]
- [0, 3]
- [1, 3]
- [1, 4]
- [2, 3]
- [3, 4]
