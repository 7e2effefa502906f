id: syn-3671
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: HEAD_UPARM, length: 0.11805057437577587, volume: 0.19514635976982736,
  height: 0.7604166666666666}
- {id: 1, label: LEG_B, length: 0.2518478168476395, volume: 0.2379909932449337, height: 0.39517195767195773}
- {id: 2, label: BODY_ARM, length: 0.09689280512240263, volume: 0.1779459594696022,
  height: 0.588107638888889}
- {id: 3, label: ARM_A, length: 0.22777813541590797, volume: 0.10720540405303979,
  height: 0.847222222222222}
- {id: 4, label: LEG_A, length: 0.30543066823827414, volume: 0.281711283462597, height: 0.24504886831275718}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
