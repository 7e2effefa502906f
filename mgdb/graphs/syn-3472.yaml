id: syn-3472
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.1804524930895154, volume: 0.11347560606976603, height: 0.7528043207312005}
- {id: 1, label: BODY, length: 0.07400891295836012, volume: 0.10652318481349374, height: 0.6812966150315549}
- {id: 2, label: HEAD_UPARM, length: 0.10629649071514272, volume: 0.16081252644942867,
  height: 0.8909321496512366}
- {id: 3, label: BODY_LEGS, length: 0.30781017537042143, volume: 0.30941297382262256,
  height: 0.2841737319648966}
- {id: 4, label: LEG_A, length: 0.22997945728439195, volume: 0.21637144066259595,
  height: 0.452785500978272}
- {id: 5, label: ARM_A, length: 0.10145247058216854, volume: 0.09340426818209296,
  height: 0.7243090007087172}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
