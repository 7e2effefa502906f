id: syn-0433
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: variant
  name: arms_raised~1-2
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 2
  pose: arms_raised
  jitter_deg: 10.0
nodes:
- {id: 0, label: BODY, length: 0.08705779093017924, volume: 0.20696721311475408, height: 0.5461229946524064}
- {id: 1, label: LEG_B, length: 0.2173070590115538, volume: 0.21990940465918896, height: 0.21177685950413222}
- {id: 2, label: ARM_B, length: 0.17394466668002795, volume: 0.10461604831751509,
  height: 0.8335561497326202}
- {id: 3, label: LEG_A, length: 0.22657942815141321, volume: 0.24169542709232095,
  height: 0.2494456762749446}
- {id: 4, label: HEAD, length: 0.11396372391186536, volume: 0.1255392579810181, height: 0.7460227272727272}
- {id: 5, label: ARM_A, length: 0.08064485277414682, volume: 0.0806729939603106, height: 0.6850649350649349}
- {id: 6, label: LOWARM_A, length: 0.10050247854081368, volume: 0.020599654874892147,
  height: 0.82260101010101}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 5]
- [1, 3]
- [2, 4]
- [2, 5]
- [4, 5]
- [4, 6]
- [5, 6]
