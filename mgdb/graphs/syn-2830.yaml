id: syn-2830
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+lunge_l+knee_raised_r+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: lunge_l
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.2060274865821018, volume: 0.1519245202101426, height: 0.7063313313313314}
- {id: 1, label: LEG_B, length: 0.23692209599831945, volume: 0.20177977913584216,
  height: 0.24722396815420064}
- {id: 2, label: UNLABELED, length: 0.014403336682443903, volume: 0.009971051785139915,
  height: 0.5255255255255254}
- {id: 3, label: HEAD, length: 0.08054374625156108, volume: 0.11150423501661841, height: 0.8910969793322733}
- {id: 4, label: BODY, length: 0.07371690158395273, volume: 0.17690575747828882, height: 0.6494435612082671}
- {id: 5, label: LEG_A, length: 0.23221925474930058, volume: 0.2545298595475501, height: 0.28349626221966656}
- {id: 6, label: ARM_A, length: 0.15616717815232042, volume: 0.09338479682641793,
  height: 0.8116554054054054}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
