id: syn-3137
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+knee_raised_l+arms_raised+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: knee_raised_l
  left_arm_pose: arms_raised
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.18895519150568837, volume: 0.09866337016147725,
  height: 0.7276864493359338}
- {id: 1, label: LEG_B, length: 0.25042136346228805, volume: 0.2670941821834196, height: 0.23444062619320344}
- {id: 2, label: LOWBODY, length: 0.0673624149210571, volume: 0.1601637951015993,
  height: 0.5829037800687286}
- {id: 3, label: BODY, length: 0.017731050967996126, volume: 0.011434752375801592,
  height: 0.679553264604811}
- {id: 4, label: LEG_A, length: 0.2139046238810274, volume: 0.24097968013598087, height: 0.4004930524428507}
- {id: 5, label: HEAD, length: 0.07652658684108994, volume: 0.12276906435911304, height: 0.7731958762886598}
- {id: 6, label: ARM_A, length: 0.18509876842085296, volume: 0.09889515568260837,
  height: 0.8502290950744559}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
