id: syn-0728
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_r+squat+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_r
  left_arm_pose: squat
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.15240924037747622, volume: 0.09202103337905806,
  height: 0.8097142857142858}
- {id: 1, label: LEG_B, length: 0.21125307536959922, volume: 0.22096479195244625,
  height: 0.46563706563706575}
- {id: 2, label: BODY, length: 0.013171872949273147, volume: 0.011545496113397346,
  height: 0.7857142857142857}
- {id: 3, label: HEAD, length: 0.07870027771421159, volume: 0.12265660722450844, height: 0.9000000000000002}
- {id: 4, label: LOWBODY, length: 0.06961868371410157, volume: 0.13557384545038864,
  height: 0.6928571428571428}
- {id: 5, label: LEG_A, length: 0.28313508992592556, volume: 0.3136716963877457, height: 0.3002801120448179}
- {id: 6, label: ARM_A, length: 0.1917117599494127, volume: 0.1035665294924554, height: 0.8546938775510203}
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
