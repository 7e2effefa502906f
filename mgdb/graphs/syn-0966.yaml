id: syn-0966
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24380387617864874, volume: 0.10952883263009844,
  height: 0.6124031007751939}
- {id: 1, label: BODY_LEGS, length: 0.3719522507834112, volume: 0.6614803094233473,
  height: 0.320168404170008}
- {id: 2, label: HEAD, length: 0.12050791678712862, volume: 0.1252637130801688, height: 0.7609011627906976}
- {id: 3, label: ARM_A, length: 0.26373595625081153, volume: 0.10372714486638537,
  height: 0.83615221987315}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
