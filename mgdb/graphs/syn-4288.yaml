id: syn-4288
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:120
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 120
nodes:
- {id: 0, label: ARM_B, length: 0.14710068318586864, volume: 0.11892797319932999,
  height: 0.7216435185185185}
- {id: 1, label: LEG_B, length: 0.23809289436339937, volume: 0.14998067259373793,
  height: 0.2250712250712251}
- {id: 2, label: HEAD, length: 0.06951266851352123, volume: 0.12459734570287335, height: 0.9297138047138048}
- {id: 3, label: UNLABELED, length: 0.017303831773433833, volume: 0.009663703131039815,
  height: 0.8348765432098765}
- {id: 4, label: BODY_LEGS, length: 0.15662651022026214, volume: 0.3563973714727484,
  height: 0.6527777777777778}
- {id: 5, label: LEG_A, length: 0.23927607293094952, volume: 0.1530730575956707, height: 0.2364766081871345}
- {id: 6, label: ARM_A, length: 0.13208733901256536, volume: 0.08735987630459993,
  height: 0.7648148148148148}
edges:
- [0, 3]
- [0, 4]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
