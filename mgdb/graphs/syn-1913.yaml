id: syn-1913
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_l+rest+reach_side_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_l
  left_arm_pose: rest
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.18770950662932154, volume: 0.1083976833976834, height: 0.7811885084612358}
- {id: 1, label: LEG_B, length: 0.2589576000476141, volume: 0.2565637065637066, height: 0.2643239113827349}
- {id: 2, label: BODY, length: 0.07850817938232849, volume: 0.1722007722007722, height: 0.6826298701298701}
- {id: 3, label: HEAD, length: 0.07816456816215193, volume: 0.11891891891891893, height: 0.9017857142857142}
- {id: 4, label: LEG_A, length: 0.21813174495917825, volume: 0.238996138996139, height: 0.4515938606847698}
- {id: 5, label: ARM_A, length: 0.17852840081940574, volume: 0.10492277992277992,
  height: 0.7402597402597402}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
