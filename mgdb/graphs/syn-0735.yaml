id: syn-0735
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.16639873112574552, volume: 0.08820871922295008,
  height: 0.7999999999999999}
- {id: 1, label: BODY, length: 0.020231279731983864, volume: 0.027445222498305853,
  height: 0.7928571428571428}
- {id: 2, label: HEAD, length: 0.07378118243738417, volume: 0.11938107070250735, height: 0.9071428571428573}
- {id: 3, label: LEG_B, length: 0.2675583636025098, volume: 0.2770499209396883, height: 0.280952380952381}
- {id: 4, label: LOWBODY, length: 0.0762675853978989, volume: 0.15439349446577819,
  height: 0.6857142857142857}
- {id: 5, label: ARM_A, length: 0.18262457194970688, volume: 0.09430765755590693,
  height: 0.8546938775510203}
- {id: 6, label: LEG_A, length: 0.21313828575477092, volume: 0.23921391461486338,
  height: 0.47535714285714287}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
