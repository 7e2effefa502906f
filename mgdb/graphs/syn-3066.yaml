id: syn-3066
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.015170038281417195, volume: 0.000614486519701974,
  height: 0.8499999999999999}
- {id: 1, label: ARM_B, length: 0.16789177760090923, volume: 0.09970043782164525,
  height: 0.8607638888888888}
- {id: 2, label: UNLABELED, length: 0.014007159423080527, volume: 0.000307243259850987,
  height: 0.859375}
- {id: 3, label: LEG_B, length: 0.20250092544287024, volume: 0.24725401336508177,
  height: 0.42777777777777776}
- {id: 4, label: BODY, length: 0.07386722341633749, volume: 0.19218065903679235, height: 0.6877777777777778}
- {id: 5, label: HEAD, length: 0.10233657813120074, volume: 0.12305092557032028, height: 0.9179347826086957}
- {id: 6, label: ARM_A, length: 0.16789177760090923, volume: 0.09970043782164525,
  height: 0.8607638888888889}
- {id: 7, label: LEG_A, length: 0.2271573223987777, volume: 0.23642368845533446, height: 0.27171474358974357}
- {id: 8, label: UNLABELED, length: 0.014007159423080534, volume: 0.000307243259850987,
  height: 0.859375}
- {id: 9, label: UNLABELED, length: 0.015170038281417195, volume: 0.0004608648897764804,
  height: 0.8499999999999999}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 8]
- [6, 9]
- [8, 9]
