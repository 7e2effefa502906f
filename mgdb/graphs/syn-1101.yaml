id: syn-1101
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25001032268883033, volume: 0.21783163034632425,
  height: 0.3723048891588218}
- {id: 1, label: BODY_ARM, length: 0.11315510343851701, volume: 0.2507459987340627,
  height: 0.5786516853932583}
- {id: 2, label: LEG_A, length: 0.3154127110355902, volume: 0.2950538023329415, height: 0.2415730337078652}
- {id: 3, label: HEAD_UPARM, length: 0.10245958300382806, volume: 0.157880459354372,
  height: 0.7528089887640449}
- {id: 4, label: ARM_A, length: 0.21896227983323438, volume: 0.07848810923229949,
  height: 0.8370786516853931}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
