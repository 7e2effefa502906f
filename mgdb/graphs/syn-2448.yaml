id: syn-2448
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2557412623877977, volume: 0.25066855434953594, height: 0.46794871794871784}
- {id: 1, label: BODY_ARM, length: 0.094276201388737, volume: 0.18554349535944628,
  height: 0.6730769230769231}
- {id: 2, label: HEAD_UPARM, length: 0.1182961269507939, volume: 0.1966336322164543,
  height: 0.8846153846153845}
- {id: 3, label: LEG_A, length: 0.29300614935451247, volume: 0.2601069686959257, height: 0.2764423076923077}
- {id: 4, label: ARM_A, length: 0.238680259918159, volume: 0.10704734937863772, height: 0.8735754985754984}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
