id: syn-1153
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.039359247981445335, volume: 0.003467105833405565,
  height: 0.9667318982387476}
- {id: 1, label: ARM_B, length: 0.15568902911450616, volume: 0.08763109993932565,
  height: 0.8891815946610468}
- {id: 2, label: UNLABELED, length: 0.020205729112990525, volume: 0.000693421166681113,
  height: 0.958904109589041}
- {id: 3, label: BODY, length: 0.01607040089671846, volume: 0.02374967495882812, height: 0.7549467275494672}
- {id: 4, label: LEG_B, length: 0.25210260132884177, volume: 0.2461645141717951, height: 0.2567004169148302}
- {id: 5, label: LOWBODY, length: 0.0637745349570873, volume: 0.1398110427320794,
  height: 0.644538110291535}
- {id: 6, label: HEAD_UPARM, length: 0.09283969105924314, volume: 0.1684146658576753,
  height: 0.8962455606291222}
- {id: 7, label: LEG_A, length: 0.24885068681987885, volume: 0.22232816156713184,
  height: 0.2567004169148302}
- {id: 8, label: ARM_A, length: 0.1111080787292884, volume: 0.10774031377307793, height: 0.6846778285134452}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 6]
- [3, 5]
- [3, 6]
- [3, 8]
- [4, 5]
- [4, 7]
- [5, 7]
- [5, 8]
