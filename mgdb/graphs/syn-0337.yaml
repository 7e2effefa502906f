id: syn-0337
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_r+arm_on_body_l+arms_raised
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_r
  left_arm_pose: arm_on_body_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.20050437678681468, volume: 0.09675925925925927,
  height: 0.8285140562248995}
- {id: 1, label: BODY_ARM, length: 0.12602324577354326, volume: 0.28827160493827164,
  height: 0.5783132530120482}
- {id: 2, label: HEAD_UPARM, length: 0.09448965240406176, volume: 0.15462962962962962,
  height: 0.7771084337349398}
- {id: 3, label: LEG_B, length: 0.2999042341413211, volume: 0.24814814814814817, height: 0.2252488213724462}
- {id: 4, label: LEG_A, length: 0.2790784908942592, volume: 0.21219135802469136, height: 0.23493975903614459}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
