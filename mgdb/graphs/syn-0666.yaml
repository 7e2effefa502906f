id: syn-0666
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+legs_together+arms_raised+knee_raised_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: legs_together
  left_arm_pose: arms_raised
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: ARM_B, length: 0.23859735574120766, volume: 0.10159539109239975,
  height: 0.7080882352941176}
- {id: 1, label: BODY_LEGS, length: 0.4016309732876564, volume: 0.6711721692887215,
  height: 0.31844466600199395}
- {id: 2, label: HEAD, length: 0.11035760430547198, volume: 0.12386439175714604, height: 0.7698529411764705}
- {id: 3, label: ARM_A, length: 0.2494140666656639, volume: 0.10336804786173277, height: 0.8301960784313726}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
