id: syn-0243
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.19380322448210385, volume: 0.09371029224904702,
  height: 0.8611111111111113}
- {id: 1, label: HEAD, length: 0.08079709434866357, volume: 0.11134053367217281, height: 0.8949652777777777}
- {id: 2, label: LEG_B, length: 0.24787286314995896, volume: 0.2560355781448539, height: 0.25966183574879215}
- {id: 3, label: BODY, length: 0.09197646508539277, volume: 0.23030495552731894, height: 0.6535947712418301}
- {id: 4, label: ARM_A, length: 0.15489010640687562, volume: 0.09085133418043202,
  height: 0.7483333333333333}
- {id: 5, label: LEG_A, length: 0.23066024652700517, volume: 0.21775730622617534,
  height: 0.27083333333333337}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
