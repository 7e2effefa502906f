id: syn-3608
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+knee_raised_r+knee_raised_r+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: knee_raised_r
  left_arm_pose: knee_raised_r
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.04172202963031865, volume: 0.0017238194914732498,
  height: 0.8385598141695703}
- {id: 1, label: ARM_B, length: 0.15873393925596307, volume: 0.10127439512405342,
  height: 0.8481768908598177}
- {id: 2, label: LEG_B, length: 0.1923618858387739, volume: 0.22508157360093575, height: 0.4631242740998839}
- {id: 3, label: BODY, length: 0.07206069113375646, volume: 0.15520531921443081, height: 0.6832855093256816}
- {id: 4, label: HEAD, length: 0.12780745879876393, volume: 0.14707874161177123, height: 0.9186291000841043}
- {id: 5, label: LEG_A, length: 0.23312985061006714, volume: 0.27371790925321676,
  height: 0.27579737335834886}
- {id: 6, label: ARM_A, length: 0.17418414473235702, volume: 0.0959182417041187, height: 0.8277003484320556}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
