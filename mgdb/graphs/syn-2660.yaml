id: syn-2660
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.23886378058639068, volume: 0.2552032254549417, height: 0.29638028050726467}
- {id: 1, label: ARM_B, length: 0.15617181327131807, volume: 0.09055246812683883,
  height: 0.8587509077705157}
- {id: 2, label: BODY, length: 0.0715020983076738, volume: 0.19189277541680283, height: 0.6977880658436214}
- {id: 3, label: HEAD, length: 0.12900458042349774, volume: 0.11234608259779884, height: 0.9310344827586207}
- {id: 4, label: LEG_A, length: 0.245115650786654, volume: 0.2610875013621009, height: 0.2816555872111427}
- {id: 5, label: ARM_A, length: 0.1593420766244658, volume: 0.08891794704151681, height: 0.8591140159767611}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
