id: syn-1216
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.2221682791783297, volume: 0.10627332503998578, height: 0.8318792411023403}
- {id: 1, label: HEAD_UPARM, length: 0.09115970959566531, volume: 0.15301226230673537,
  height: 0.7705488621151273}
- {id: 2, label: LEG_B, length: 0.28790493735368405, volume: 0.24506842011729163,
  height: 0.22432587492828446}
- {id: 3, label: BODY_ARM, length: 0.1162465523195278, volume: 0.27563532966056514,
  height: 0.5725122713074519}
- {id: 4, label: LEG_A, length: 0.2825205215527932, volume: 0.22001066287542206, height: 0.23493975903614459}
edges:
- [0, 1]
- [0, 3]
- [1, 3]
- [2, 3]
- [2, 4]
- [3, 4]
