id: syn-1063
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_l+t_pose+arms_forward
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_l
  left_arm_pose: t_pose
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.15480657504713502, volume: 0.10783170359738047,
  height: 0.8341995841995843}
- {id: 1, label: BODY, length: 0.07108882263071643, volume: 0.14003767829909394, height: 0.668918918918919}
- {id: 2, label: UNLABELED, length: 0.014936149424079026, volume: 0.006010585807840676,
  height: 0.7702702702702702}
- {id: 3, label: LEG_B, length: 0.2682638010016838, volume: 0.27855028258724324, height: 0.2846463484761356}
- {id: 4, label: HEAD, length: 0.09470499939361446, volume: 0.13653897909751506, height: 0.891891891891892}
- {id: 5, label: LEG_A, length: 0.21767289421657282, volume: 0.2224813851260429, height: 0.4512802275960172}
- {id: 6, label: ARM_A, length: 0.17852675828619824, volume: 0.10854938548488383,
  height: 0.8411138411138412}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
