id: syn-1378
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together~1-0
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.18056736082514685, volume: 0.08871808233454925,
  height: 0.8425751879699246}
- {id: 1, label: BODY_LEGS, length: 0.21796491795430012, volume: 0.5502866076081292,
  height: 0.5328947368421052}
- {id: 2, label: BODY, length: 0.023092645598647425, volume: 0.02071391349661282,
  height: 0.7960526315789473}
- {id: 3, label: HEAD, length: 0.08774055859733723, volume: 0.10982282438770194, height: 0.9136513157894737}
- {id: 4, label: ARM_A, length: 0.19762568504811595, volume: 0.0892391870766024, height: 0.7723285486443381}
- {id: 5, label: LEG_B, length: 0.1526246283592087, volume: 0.0738665971860344, height: 0.12426900584795322}
- {id: 6, label: LEG_A, length: 0.14038420361724366, volume: 0.06735278791037, height: 0.13870614035087717}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [5, 6]
