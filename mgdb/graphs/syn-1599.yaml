id: syn-1599
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_r+squat+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_r
  left_arm_pose: squat
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17242651149905783, volume: 0.10353361748934416,
  height: 0.8306451612903225}
- {id: 1, label: BODY, length: 0.07938942864195979, volume: 0.2051423071634814, height: 0.6675925925925926}
- {id: 2, label: HEAD, length: 0.08402279863491165, volume: 0.1186580503231129, height: 0.8949652777777777}
- {id: 3, label: LEG_B, length: 0.24788218154629732, volume: 0.2600027498968789, height: 0.27372685185185186}
- {id: 4, label: ARM_A, length: 0.19408551021616546, volume: 0.09885879279527018,
  height: 0.8510802469135802}
- {id: 5, label: LEG_A, length: 0.22219356946160781, volume: 0.21380448233191254,
  height: 0.2839147286821705}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
