id: syn-3144
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.24975674460248573, volume: 0.21592755978639425,
  height: 0.3944697514584832}
- {id: 1, label: BODY_ARM, length: 0.0947391719642074, volume: 0.21337357789644765,
  height: 0.592401680030546}
- {id: 2, label: LEG_A, length: 0.3225712319967846, volume: 0.294094884296881, height: 0.24324987727049582}
- {id: 3, label: HEAD_UPARM, length: 0.09771608623676267, volume: 0.175296029719062,
  height: 0.7680412371134021}
- {id: 4, label: ARM_A, length: 0.23521676519975948, volume: 0.10130794830121508,
  height: 0.8456394538868764}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
