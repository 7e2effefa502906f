id: syn-3652
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+legs_together+lunge_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: legs_together
  left_arm_pose: lunge_l
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.22066722710865244, volume: 0.11306456501970294,
  height: 0.7650602409638554}
- {id: 1, label: BODY_LEGS, length: 0.3912035709134342, volume: 0.6599575628978478,
  height: 0.3573706591070163}
- {id: 2, label: HEAD, length: 0.11749259406648306, volume: 0.12179448317672022, height: 0.8909321496512366}
- {id: 3, label: ARM_A, length: 0.27063660791143024, volume: 0.10518338890572901,
  height: 0.874266295953043}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
