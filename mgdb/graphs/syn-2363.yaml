id: syn-2363
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+legs_together+arms_forward+head_on_shoulder_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: legs_together
  left_arm_pose: arms_forward
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.23471566508060515, volume: 0.096140619029423, height: 0.7705627705627704}
- {id: 1, label: BODY_LEGS, length: 0.3697803142558941, volume: 0.657470385938097,
  height: 0.35271078128220984}
- {id: 2, label: UNLABELED, length: 0.017372209217037228, volume: 0.008788689338937714,
  height: 0.7662337662337662}
- {id: 3, label: HEAD, length: 0.11795984866084566, volume: 0.1311425296140619, height: 0.8896103896103896}
- {id: 4, label: ARM_A, length: 0.2601719627856178, volume: 0.10645777607948032, height: 0.8304267161410017}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
