id: syn-3129
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+lunge_l+a_pose+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: lunge_l
  left_arm_pose: a_pose
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.19524651702852902, volume: 0.1619262603461249, height: 0.7085835835835835}
- {id: 1, label: LEG_B, length: 0.23767985422041768, volume: 0.2039879608728367, height: 0.24753823591032892}
- {id: 2, label: UNLABELED, length: 0.015117462086283043, volume: 0.00692249811888638,
  height: 0.5255255255255254}
- {id: 3, label: BODY, length: 0.07187367465978607, volume: 0.15929270127915726, height: 0.6494435612082671}
- {id: 4, label: HEAD, length: 0.07710914047074609, volume: 0.1165537998495109, height: 0.8910969793322733}
- {id: 5, label: LEG_A, length: 0.22904461417648836, volume: 0.24326561324303986,
  height: 0.27602070155261654}
- {id: 6, label: ARM_A, length: 0.17392873735774977, volume: 0.10805116629044394,
  height: 0.7204391891891893}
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
