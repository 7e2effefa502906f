id: syn-2300
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+knee_raised_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.2061206675976346, volume: 0.172737686139748, height: 0.7266214177978885}
- {id: 1, label: LEG_B, length: 0.22757894199429643, volume: 0.21588392516227567,
  height: 0.2639353400222965}
- {id: 2, label: BODY, length: 0.07563120308823143, volume: 0.11989308896525391, height: 0.6666666666666665}
- {id: 3, label: HEAD, length: 0.08884702160697248, volume: 0.1277586865215731, height: 0.8903133903133903}
- {id: 4, label: LOWARM_A, length: 0.027050969839398576, volume: 0.03276059564719359,
  height: 0.5717948717948718}
- {id: 5, label: ARM_A, length: 0.18736161581088726, volume: 0.1570828560519282, height: 0.7398676592224979}
- {id: 6, label: LEG_A, length: 0.18740958006257938, volume: 0.17388316151202748,
  height: 0.4598059598059598}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
