id: syn-4278
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.14976227003483927, volume: 0.09084915611814347,
  height: 0.7390350877192983}
- {id: 1, label: HEAD_UPARM, length: 0.08781212369077684, volume: 0.16126054852320673,
  height: 0.9078947368421053}
- {id: 2, label: LEG_B, length: 0.24194875330396035, volume: 0.15334915611814345,
  height: 0.2300853485064011}
- {id: 3, label: BODY_LEGS, length: 0.14414309176602355, volume: 0.31737869198312235,
  height: 0.6122076023391813}
- {id: 4, label: BODY, length: 0.021414875007884884, volume: 0.025975738396624475,
  height: 0.7949561403508771}
- {id: 5, label: LEG_A, length: 0.24278632229097638, volume: 0.15888713080168776,
  height: 0.2200657894736842}
- {id: 6, label: ARM_A, length: 0.11213256390553882, volume: 0.09229957805907173,
  height: 0.6890838206627681}
edges:
- [0, 1]
- [0, 4]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
