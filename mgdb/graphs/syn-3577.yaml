id: syn-3577
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose+walk_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
  left_arm_pose: walk_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19397707738272874, volume: 0.10721906116642957,
  height: 0.9064679771718451}
- {id: 1, label: LEG_B, length: 0.24480608028247106, volume: 0.24353959222380273,
  height: 0.26756080927483517}
- {id: 2, label: BODY, length: 0.07021116097346677, volume: 0.17454954954954954, height: 0.6633593196314671}
- {id: 3, label: HEAD, length: 0.09168751184607918, volume: 0.12422949265054525, height: 0.8909321496512366}
- {id: 4, label: LEG_A, length: 0.24442653512843038, volume: 0.2381460407776197, height: 0.26756080927483517}
- {id: 5, label: ARM_A, length: 0.154891634386824, volume: 0.11231626363205309, height: 0.7095970087245533}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
