id: syn-1504
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+kick_r+t_pose+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: kick_r
  left_arm_pose: t_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: LEG_B, length: 0.23354032301976158, volume: 0.23735563520509756,
  height: 0.3943376068376068}
- {id: 1, label: ARM_B, length: 0.16828959701481114, volume: 0.0990309305721492, height: 0.7010073260073261}
- {id: 2, label: BODY, length: 0.08144433859137008, volume: 0.20469932297889284, height: 0.6797385620915033}
- {id: 3, label: LEG_A, length: 0.25689765018313193, volume: 0.25461303597504314,
  height: 0.25393162393162394}
- {id: 4, label: HEAD, length: 0.08220154131888684, volume: 0.10699588477366255, height: 0.9030448717948717}
- {id: 5, label: ARM_A, length: 0.17762654987203835, volume: 0.09730519049515465,
  height: 0.8295625942684764}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
