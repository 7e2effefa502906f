id: syn-3239
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+knee_raised_r+reach_side_l+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: knee_raised_r
  left_arm_pose: reach_side_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: BODY_ARM, length: 0.11645296071714295, volume: 0.235407957888218,
  height: 0.5876288659793814}
- {id: 1, label: HEAD_UPARM, length: 0.09959108003805829, volume: 0.16287350983124324,
  height: 0.7628865979381444}
- {id: 2, label: ARM_A, length: 0.20724707322285868, volume: 0.103111936832327, height: 0.8356763511402686}
- {id: 3, label: LEG_B, length: 0.2724390805631929, volume: 0.2416008670072767, height: 0.4022812020179864}
- {id: 4, label: LEG_A, length: 0.30426980545874716, volume: 0.25700572844093517,
  height: 0.22913829994164556}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
