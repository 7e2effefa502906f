id: syn-2367
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together+arm_raised_l+knee_raised_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
  left_arm_pose: arm_raised_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.2362776821724854, volume: 0.10719987835474797, height: 0.6583732057416267}
- {id: 1, label: BODY_LEGS, length: 0.37273723611757453, volume: 0.6531589751387517,
  height: 0.28604845446950716}
- {id: 2, label: HEAD, length: 0.11675076104368665, volume: 0.13388580551965332, height: 0.7204678362573099}
- {id: 3, label: ARM_A, length: 0.2742343206662536, volume: 0.10575534098684712, height: 0.8154970760233918}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
