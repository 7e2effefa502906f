id: syn-1925
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+t_pose+arms_forward+t_pose
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: t_pose
  left_arm_pose: arms_forward
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.17449682829386373, volume: 0.10912052117263844,
  height: 0.8418640183346067}
- {id: 1, label: LEG_B, length: 0.24324115541531946, volume: 0.25196397777351986,
  height: 0.26785714285714285}
- {id: 2, label: BODY, length: 0.07395806244657148, volume: 0.1833684613910711, height: 0.6696428571428571}
- {id: 3, label: HEAD, length: 0.08282936654577358, volume: 0.1181260777926806, height: 0.8953399541634834}
- {id: 4, label: LEG_A, length: 0.24284279646680643, volume: 0.24238359839049628,
  height: 0.26785714285714285}
- {id: 5, label: ARM_A, length: 0.18263179083166534, volume: 0.09503736347959381,
  height: 0.8404452690166974}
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
