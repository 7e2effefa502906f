id: syn-2755
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+knee_raised_l+a_pose+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: knee_raised_l
  left_arm_pose: a_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.1726690548068408, volume: 0.09508870618779748, height: 0.8538908246225317}
- {id: 1, label: LEG_B, length: 0.2641690568796357, volume: 0.2597360450021635, height: 0.2706703482129161}
- {id: 2, label: LOWBODY, length: 0.07587844460329615, volume: 0.1847684984855041,
  height: 0.6890243902439025}
- {id: 3, label: LEG_A, length: 0.22698515977927977, volume: 0.24945910861099088,
  height: 0.45934959349593485}
- {id: 4, label: BODY, length: 0.014376577869912633, volume: 0.010817827780181739,
  height: 0.8035230352303523}
- {id: 5, label: HEAD, length: 0.07251714215335175, volume: 0.10774556469061011, height: 0.9085365853658537}
- {id: 6, label: ARM_A, length: 0.17340456390768305, volume: 0.09238424924275206,
  height: 0.7505900865460268}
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
