id: syn-4078
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2610
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2610
nodes:
- {id: 0, label: ARM_A, length: 0.15021199212607653, volume: 0.09453302961275627,
  height: 0.6664462081128748}
- {id: 1, label: LEG_A, length: 0.2305061727693044, volume: 0.12920779549481146, height: 0.20833333333333334}
- {id: 2, label: BODY, length: 0.036083423500669266, volume: 0.03454821564160972,
  height: 0.7657407407407408}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.11956475630726876, volume: 0.2363958491521134,
  height: 0.9024691358024692}
- {id: 4, label: BODY_LEGS, length: 0.16417301082606783, volume: 0.3229562136168059,
  height: 0.5763888888888888}
- {id: 5, label: LEG_B, length: 0.18848679899326864, volume: 0.12338648443432043,
  height: 0.20833333333333334}
- {id: 6, label: ARM_B, length: 0.11097384547734443, volume: 0.05897241204758289,
  height: 0.689236111111111}
edges:
- [0, 2]
- [0, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [4, 5]
- [4, 6]
