id: syn-0251
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+walk_r+arms_raised+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: walk_r
  left_arm_pose: arms_raised
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.18032171503438266, volume: 0.0955205244264086, height: 0.6346815834767643}
- {id: 1, label: BODY, length: 0.09112893465688661, volume: 0.22241298579678473, height: 0.578549492085991}
- {id: 2, label: LEG_B, length: 0.2471666653700959, volume: 0.25159981270485404, height: 0.2199018295403837}
- {id: 3, label: HEAD, length: 0.07229362390865078, volume: 0.10457312314655844, height: 0.7823293172690765}
- {id: 4, label: ARM_A, length: 0.17571089048019584, volume: 0.10129545809271107,
  height: 0.8285140562248995}
- {id: 5, label: LEG_A, length: 0.2333781705497883, volume: 0.22459809583268295, height: 0.23504016064257033}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
