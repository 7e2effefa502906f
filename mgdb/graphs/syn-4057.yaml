id: syn-4057
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1980
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1980
nodes:
- {id: 0, label: ARM_B, length: 0.1934872477381945, volume: 0.1210289389067524, height: 0.8340345956054229}
- {id: 1, label: LOWBODY, length: 0.11558198802211576, volume: 0.28565916398713825,
  height: 0.5797101449275363}
- {id: 2, label: LEG_B, length: 0.21033362980577858, volume: 0.1705466237942122, height: 0.22732919254658387}
- {id: 3, label: BODY, length: 0.023773085228269028, volume: 0.028167202572347266,
  height: 0.7318840579710145}
- {id: 4, label: HEAD, length: 0.08424412974100458, volume: 0.12938906752411575, height: 0.8240165631469979}
- {id: 5, label: LEG_A, length: 0.21557794104685724, volume: 0.18546623794212216,
  height: 0.24265010351966876}
- {id: 6, label: ARM_A, length: 0.15700197841778035, volume: 0.0797427652733119, height: 0.8556521739130435}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
