id: syn-1934
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.172614575990241, volume: 0.10517768437141765, height: 0.79382889200561}
- {id: 1, label: LEG_B, length: 0.2551161856083932, volume: 0.24321742453190678, height: 0.20960530373111314}
- {id: 2, label: BODY, length: 0.0787532659696119, volume: 0.1965991593427589, height: 0.5436913895993181}
- {id: 3, label: HEAD, length: 0.07387693670666105, volume: 0.11721436759648453, height: 0.733016304347826}
- {id: 4, label: ARM_A, length: 0.1860645470465763, volume: 0.10221627818112343, height: 0.8046772068511199}
- {id: 5, label: LEG_A, length: 0.20747405462216556, volume: 0.23414214749713413,
  height: 0.23922333704942392}
- {id: 6, label: UNLABELED, length: 0.026100434056350843, volume: 0.0014329384791746274,
  height: 0.9869565217391305}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 6]
