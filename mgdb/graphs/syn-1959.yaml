id: syn-1959
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+walk_r+walk_r+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: walk_r
  left_arm_pose: walk_r
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19041252065342057, volume: 0.10105724354700447,
  height: 0.8727619047619045}
- {id: 1, label: LEG_B, length: 0.26518982386518286, volume: 0.24754738546528243,
  height: 0.26305555555555554}
- {id: 2, label: UNLABELED, length: 0.013527198773632391, volume: 0.005810077150204782,
  height: 0.7866666666666666}
- {id: 3, label: HEAD, length: 0.07654357550382399, volume: 0.12277359748547481, height: 0.8999999999999999}
- {id: 4, label: BODY, length: 0.09007077427745637, volume: 0.20887703590818174, height: 0.6599999999999998}
- {id: 5, label: LEG_A, length: 0.21336734446380984, volume: 0.21783026954948093,
  height: 0.2933333333333333}
- {id: 6, label: ARM_A, length: 0.15088876246267408, volume: 0.0961043908943709, height: 0.683076923076923}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
