id: syn-0766
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+walk_l+arm_on_body_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: walk_l
  left_arm_pose: arm_on_body_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_A, length: 0.18955826011533675, volume: 0.1106737149926892, height: 0.7650462962962963}
- {id: 1, label: LEG_B, length: 0.2965224331214484, volume: 0.23923068271285566, height: 0.27789069557362245}
- {id: 2, label: BODY_ARM, length: 0.1041744255893478, volume: 0.24294230120346413,
  height: 0.6730324074074074}
- {id: 3, label: HEAD_UPARM, length: 0.10851142513204612, volume: 0.17410864919581598,
  height: 0.888888888888889}
- {id: 4, label: LEG_A, length: 0.30123345604182084, volume: 0.23304465189517487,
  height: 0.260837542087542}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
