id: syn-0390
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_l+head_on_shoulder_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.19350304334317223, volume: 0.10304054054054056,
  height: 0.8504464285714286}
- {id: 1, label: LEG_B, length: 0.27063911545405833, volume: 0.2553746928746929, height: 0.23378191856452712}
- {id: 2, label: BODY, length: 0.08056848984485827, volume: 0.19272113022113024, height: 0.6006944444444445}
- {id: 3, label: HEAD_UPARM, length: 0.21005442371642558, volume: 0.21790540540540546,
  height: 0.7972883597883597}
- {id: 4, label: LEG_A, length: 0.24523492764148552, volume: 0.230958230958231, height: 0.3881330309901739}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
