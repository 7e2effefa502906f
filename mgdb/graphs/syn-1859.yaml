id: syn-1859
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1876122458045155, volume: 0.10585885486018644, height: 0.7367965367965368}
- {id: 1, label: LEG_B, length: 0.25784959396827845, volume: 0.24215331938367893,
  height: 0.40440954394442763}
- {id: 2, label: BODY, length: 0.02580149904953835, volume: 0.039661403842495724,
  height: 0.7653679653679654}
- {id: 3, label: HEAD_UPARM, length: 0.08826365306818036, volume: 0.16520829370363327,
  height: 0.8961038961038961}
- {id: 4, label: LOWBODY, length: 0.0712030693569391, volume: 0.1336313486779532,
  height: 0.65001665001665}
- {id: 5, label: LEG_A, length: 0.27297526032757014, volume: 0.2405364276203158, height: 0.2629207527166711}
- {id: 6, label: ARM_A, length: 0.09629467842497828, volume: 0.07295035191173674,
  height: 0.7163228927934809}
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
