id: syn-2744
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1730466309775948, volume: 0.09335203971508743, height: 0.8538908246225317}
- {id: 1, label: LEG_B, length: 0.2647467165016212, volume: 0.2593352039715088, height: 0.2706703482129161}
- {id: 2, label: LOWBODY, length: 0.0760443683270817, volume: 0.1835743578674725,
  height: 0.6890243902439025}
- {id: 3, label: LEG_A, length: 0.2308450976493411, volume: 0.24832721778545225, height: 0.4588306521363084}
- {id: 4, label: BODY, length: 0.014408015195070524, volume: 0.010684221886466654,
  height: 0.8035230352303523}
- {id: 5, label: HEAD, length: 0.07267571570249706, volume: 0.109648176127779, height: 0.9085365853658537}
- {id: 6, label: ARM_A, length: 0.1682334556467935, volume: 0.09507878264623357, height: 0.8550135501355012}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
