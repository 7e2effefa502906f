id: syn-2336
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: rest+knee_raised_r+rest+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: rest
  leg_pose: knee_raised_r
  left_arm_pose: rest
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.25944288434828683, volume: 0.25323864523177775,
  height: 0.46794871794871784}
- {id: 1, label: HEAD_UPARM, length: 0.11558189545105421, volume: 0.19455283283908228,
  height: 0.8846153846153845}
- {id: 2, label: BODY_ARM, length: 0.0951258046608971, volume: 0.19244576244732325,
  height: 0.6730769230769231}
- {id: 3, label: LEG_A, length: 0.2933356453019606, volume: 0.2509754955517403, height: 0.2764423076923077}
- {id: 4, label: ARM_A, length: 0.2072722677039201, volume: 0.10785078820040582, height: 0.749920861031972}
- {id: 5, label: UNLABELED, length: 0.029241502533881244, volume: 0.0009364757296706728,
  height: 0.6463675213675213}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
