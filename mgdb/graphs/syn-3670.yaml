id: syn-3670
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_l+reach_side_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_l
  left_arm_pose: reach_side_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1945055954659092, volume: 0.10674679387894183, height: 0.7104166666666666}
- {id: 1, label: BODY, length: 0.06776587543260071, volume: 0.14509633851682052, height: 0.5828703703703704}
- {id: 2, label: UNLABELED, length: 0.010998559805135482, volume: 0.003717241806579518,
  height: 0.6666666666666667}
- {id: 3, label: HEAD, length: 0.09322462594861948, volume: 0.1265720835140326, height: 0.765625}
- {id: 4, label: ARM_A, length: 0.18576885702756202, volume: 0.11269438076946905,
  height: 0.847511574074074}
- {id: 5, label: LEG_B, length: 0.2450932363211297, volume: 0.2672696858930674, height: 0.23564369658119655}
- {id: 6, label: LEG_A, length: 0.20264324999904348, volume: 0.23790347562108916,
  height: 0.39566798941798936}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
