id: syn-2703
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+squat
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_A, length: 0.2063911369759613, volume: 0.09951603145795522, height: 0.6906249999999999}
- {id: 1, label: LEG_B, length: 0.29291064094455044, volume: 0.26164549304295215,
  height: 0.24558423913043476}
- {id: 2, label: BODY_ARM, length: 0.08849811562461085, volume: 0.21828997781810844,
  height: 0.609375}
- {id: 3, label: HEAD_UPARM, length: 0.10376576497260885, volume: 0.16333938294010888,
  height: 0.8671875000000001}
- {id: 4, label: LEG_A, length: 0.30843434148226856, volume: 0.2572091147408751, height: 0.24524456521739127}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
