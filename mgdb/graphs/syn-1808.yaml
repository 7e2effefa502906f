id: syn-1808
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17841195727532314, volume: 0.10816482258679894,
  height: 0.5861445783132531}
- {id: 1, label: BODY, length: 0.0852589924537594, volume: 0.19906524227394123, height: 0.5252259036144579}
- {id: 2, label: LEG_B, length: 0.24239798788637268, volume: 0.2552460892789012, height: 0.21742785093863826}
- {id: 3, label: HEAD, length: 0.07959718779596028, volume: 0.11655856543304083, height: 0.7398343373493975}
- {id: 4, label: LEG_A, length: 0.22676626123616148, volume: 0.22510492178557803,
  height: 0.2271944922547332}
- {id: 5, label: ARM_A, length: 0.18756761335242303, volume: 0.09586035864173979,
  height: 0.8141942771084337}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
