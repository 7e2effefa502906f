id: syn-2834
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+knee_raised_l+squat+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: knee_raised_l
  left_arm_pose: squat
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19429602049658656, volume: 0.10118723450604511,
  height: 0.820446735395189}
- {id: 1, label: BODY, length: 0.0813725498601542, volume: 0.1757978433721817, height: 0.5728092783505155}
- {id: 2, label: HEAD, length: 0.07188071472568404, volume: 0.11610935627927242, height: 0.7415807560137457}
- {id: 3, label: LEG_B, length: 0.260836171683968, volume: 0.2995316414333951, height: 0.23786316776007496}
- {id: 4, label: ARM_A, length: 0.1851238674576938, volume: 0.09182006317394621, height: 0.702061855670103}
- {id: 5, label: LEG_A, length: 0.2064906757759134, volume: 0.2155538612351596, height: 0.38214620431115265}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
