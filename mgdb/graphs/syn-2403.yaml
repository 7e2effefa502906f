id: syn-2403
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+knee_raised_r+knee_raised_l+arms_forward
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1680614141806679, volume: 0.11231519467451041, height: 0.8371794871794873}
- {id: 1, label: LEG_B, length: 0.21044199198732622, volume: 0.23895038315659106,
  height: 0.46794871794871784}
- {id: 2, label: BODY, length: 0.07144786606697043, volume: 0.15597182444461646, height: 0.6666666666666669}
- {id: 3, label: UNLABELED, length: 0.013636035091653275, volume: 0.00688907810202028,
  height: 0.7692307692307692}
- {id: 4, label: HEAD, length: 0.08983563978475931, volume: 0.13507237402275718, height: 0.8910256410256411}
- {id: 5, label: LEG_A, length: 0.24110617566749637, volume: 0.2557473488660113, height: 0.2764423076923077}
- {id: 6, label: ARM_A, length: 0.15409947421131306, volume: 0.09118352813685271,
  height: 0.7635327635327636}
- {id: 7, label: UNLABELED, length: 0.019765292997582874, volume: 0.001548107438656243,
  height: 0.6217948717948718}
- {id: 8, label: UNLABELED, length: 0.03160611001223066, volume: 0.002322161157984364,
  height: 0.6089743589743588}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
- [6, 7]
- [6, 8]
- [7, 8]
