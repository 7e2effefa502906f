id: syn-4484
topology: BODY+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:2715
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 2715
nodes:
- {id: 0, label: LEG_B, length: 0.1034079807834842, volume: 0.06267684129297778, height: 0.222972972972973}
- {id: 1, label: LOWARM_B, length: 0.09503511929771971, volume: 0.07879619308925662,
  height: 0.5994208494208494}
- {id: 2, label: LEG_A, length: 0.20215670823564688, volume: 0.060361828003086676,
  height: 0.04426840633737187}
- {id: 3, label: BODY, length: 0.020213875754804034, volume: 0.021949755637486065,
  height: 0.6013513513513513}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.19391747420712355, volume: 0.3800908857069364,
  height: 0.810810810810811}
- {id: 5, label: UNLABELED, length: 0.0404277515096081, volume: 0.0048872502786590066,
  height: 0.12548262548262548}
- {id: 6, label: BODY_LEGS, length: 0.1272236367788045, volume: 0.2370745091314413,
  height: 0.4527027027027027}
- {id: 7, label: LEG_A, length: 0.11551240111129803, volume: 0.06216239389522421,
  height: 0.222972972972973}
- {id: 8, label: LOWARM_A, length: 0.10210505232151096, volume: 0.09200034296493183,
  height: 0.6245173745173745}
edges:
- [0, 2]
- [0, 5]
- [0, 6]
- [0, 7]
- [1, 3]
- [1, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [3, 8]
- [5, 7]
- [6, 7]
- [6, 8]
