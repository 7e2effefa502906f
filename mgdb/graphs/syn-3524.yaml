id: syn-3524
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.19971558115065863, volume: 0.10130477597242739,
  height: 0.8390318028872245}
- {id: 1, label: LEG_B, length: 0.2603322507135891, volume: 0.2743106843919252, height: 0.2725517454433117}
- {id: 2, label: LOWBODY, length: 0.07187085566323, volume: 0.15269571639586413, height: 0.6746987951807228}
- {id: 3, label: BODY, length: 0.016629428753850845, volume: 0.015201870999507632,
  height: 0.783132530120482}
- {id: 4, label: HEAD, length: 0.08682301606981713, volume: 0.1299236829148203, height: 0.9031419796834397}
- {id: 5, label: LEG_A, length: 0.21557250450059942, volume: 0.23233628754308222,
  height: 0.4573532224134633}
- {id: 6, label: ARM_A, length: 0.14905636314825468, volume: 0.09422698178237322,
  height: 0.7511527591848876}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
