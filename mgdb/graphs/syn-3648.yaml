id: syn-3648
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+knee_raised_r+lunge_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: knee_raised_r
  left_arm_pose: lunge_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.038254106057167475, volume: 0.0017206415534935164,
  height: 0.8385598141695703}
- {id: 1, label: ARM_B, length: 0.14134974585989374, volume: 0.09119400233515637,
  height: 0.8519538421190664}
- {id: 2, label: LEG_B, length: 0.17637281904631533, volume: 0.22712468506114417,
  height: 0.4628339140534262}
- {id: 3, label: BODY, length: 0.060389738178267115, volume: 0.035027345910403726,
  height: 0.7804878048780488}
- {id: 4, label: LOWBODY, length: 0.061965664233449215, volume: 0.1407238984821483,
  height: 0.6775914634146343}
- {id: 5, label: HEAD, length: 0.11442043908705106, volume: 0.13433294414060098, height: 0.920505871725384}
- {id: 6, label: LEG_A, length: 0.21375216185188747, volume: 0.2730903951330424, height: 0.27579737335834886}
- {id: 7, label: ARM_A, length: 0.16897987661649413, volume: 0.09604866957537021,
  height: 0.8817750677506776}
- {id: 8, label: UNLABELED, length: 0.011712549993633395, volume: 0.0002458059362133595,
  height: 0.9146341463414634}
- {id: 9, label: UNLABELED, length: 0.012802899075841019, volume: 0.000491611872426719,
  height: 0.9054878048780489}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 7]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
- [7, 8]
- [7, 9]
- [8, 9]
