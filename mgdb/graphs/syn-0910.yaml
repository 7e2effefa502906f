id: syn-0910
topology: ARM*2+BODY+BODY_ARM+HEAD_UPARM+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: upper_arm_on_body_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
  seed: 1
  index: 1
  pose: upper_arm_on_body_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.06056553971181305, volume: 0.014260869565217393,
  height: 0.638888888888889}
- {id: 1, label: ARM_B, length: 0.08013691782325015, volume: 0.088, height: 0.773148148148148}
- {id: 2, label: BODY, length: 0.07215427094593584, volume: 0.06730434782608696, height: 0.6376262626262627}
- {id: 3, label: LEG_B, length: 0.23317741915569584, volume: 0.21956521739130436,
  height: 0.2711805555555556}
- {id: 4, label: BODY_ARM, length: 0.08049641562063327, volume: 0.12634782608695652,
  height: 0.6587301587301587}
- {id: 5, label: LEG_A, length: 0.2522556688369683, volume: 0.23356521739130437, height: 0.2591540404040404}
- {id: 6, label: UNLABELED, length: 0.017226921096627615, volume: 0.0076521739130434785,
  height: 0.7654320987654322}
- {id: 7, label: HEAD_UPARM, length: 0.10108924553099477, volume: 0.15895652173913044,
  height: 0.8952546296296297}
- {id: 8, label: ARM_A, length: 0.10289760127808134, volume: 0.08434782608695653,
  height: 0.7387152777777778}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 6]
- [1, 7]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
- [4, 8]
- [6, 7]
- [6, 8]
