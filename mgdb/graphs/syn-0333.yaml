id: syn-0333
topology: ARM+BODY_ARM+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: BODY_ARM, length: 0.12669441245599453, volume: 0.27025326411829476,
  height: 0.6066760037348273}
- {id: 1, label: HEAD, length: 0.08835177195606797, volume: 0.1217555450684285, height: 0.7797619047619048}
- {id: 2, label: LEG_B, length: 0.27867365548779394, volume: 0.24319647632531066,
  height: 0.38869992441421014}
- {id: 3, label: ARM_A, length: 0.19428407198681574, volume: 0.09690105395626868,
  height: 0.8456790123456791}
- {id: 4, label: LEG_A, length: 0.31199608811332785, volume: 0.26789366053169733,
  height: 0.23378191856452712}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [2, 4]
