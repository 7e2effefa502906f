id: syn-0258
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_r+arms_raised+arm_on_body_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_r
  left_arm_pose: arms_raised
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.2780577075264634, volume: 0.24747553208016157, height: 0.388416477702192}
- {id: 1, label: BODY_ARM, length: 0.10033672284456617, volume: 0.23629019729687742,
  height: 0.6006944444444445}
- {id: 2, label: HEAD_UPARM, length: 0.09878873581763309, volume: 0.16482833618145099,
  height: 0.7797619047619048}
- {id: 3, label: LEG_A, length: 0.3068620474819143, volume: 0.256796644399565, height: 0.23378191856452712}
- {id: 4, label: ARM_A, length: 0.21595478632942297, volume: 0.094609290041945, height: 0.8504464285714286}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
