id: syn-3193
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_l+lunge_l+knee_raised_l+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_l
  leg_pose: lunge_l
  left_arm_pose: knee_raised_l
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.1905243468532837, volume: 0.16221920699532638, height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.23193140484504515, volume: 0.2043570028644655, height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.014751835955401452, volume: 0.0069350218603949935,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.07013536081926755, volume: 0.15958088346148047, height: 0.6494435612082671}
- {id: 4, label: HEAD, length: 0.07524420331892712, volume: 0.11676466154078093, height: 0.8910969793322733}
- {id: 5, label: LEG_A, length: 0.22350501397093517, volume: 0.2430272878034072, height: 0.27602070155261654}
- {id: 6, label: ARM_A, length: 0.1698995220547747, volume: 0.10613598673300165, height: 0.7334152334152333}
- {id: 7, label: UNLABELED, length: 0.0240083121823652, volume: 0.0009799487411427709,
  height: 0.5567567567567567}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [6, 7]
