id: syn-0683
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together+arm_raised_l+head_on_shoulder_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
  left_arm_pose: arm_raised_l
  right_arm_pose: head_on_shoulder_l
nodes:
- {id: 0, label: ARM_B, length: 0.21398474674351803, volume: 0.09144119271120929,
  height: 0.658008658008658}
- {id: 1, label: BODY_LEGS, length: 0.4044065437813998, volume: 0.693097736057427,
  height: 0.3130681818181818}
- {id: 2, label: UNLABELED, length: 0.021069866923318876, volume: 0.008503589177250139,
  height: 0.6603535353535352}
- {id: 3, label: HEAD, length: 0.097610829033687, volume: 0.10789618995030371, height: 0.7551406926406926}
- {id: 4, label: ARM_A, length: 0.26292801351807626, volume: 0.09906129210381005,
  height: 0.8285123966942148}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
