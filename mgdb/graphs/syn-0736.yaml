id: syn-0736
topology: ARM+BODY_ARM+BODY_LEGS+HEAD_UPARMS_BODY+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_A, length: 0.24315023120357923, volume: 0.20076019350380095,
  height: 0.4621693121693123}
- {id: 1, label: BODY_LEGS, length: 0.3383658985915487, volume: 0.34346924671734624,
  height: 0.30622710622710625}
- {id: 2, label: HEAD_UPARMS_BODY, length: 0.11111884376804312, volume: 0.20651923519926282,
  height: 0.8857142857142858}
- {id: 3, label: BODY_ARM, length: 0.08378712529026403, volume: 0.14432158488827457,
  height: 0.6995670995670995}
- {id: 4, label: ARM_A, length: 0.22357790114656495, volume: 0.10492973969131536,
  height: 0.8546938775510203}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
