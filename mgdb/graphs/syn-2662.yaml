id: syn-2662
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17438462207018884, volume: 0.09817474889296898,
  height: 0.6231060606060607}
- {id: 1, label: LEG_B, length: 0.2597235778854317, volume: 0.2593152608273031, height: 0.2241916015500921}
- {id: 2, label: BODY, length: 0.08032269419789623, volume: 0.18760125283507934, height: 0.5759556347791642}
- {id: 3, label: HEAD, length: 0.0720422127008692, volume: 0.10973107247002914, height: 0.7518939393939394}
- {id: 4, label: LEG_A, length: 0.22608130345511188, volume: 0.24559887676854947,
  height: 0.379826635145784}
- {id: 5, label: ARM_A, length: 0.18744558969050226, volume: 0.09957878820606976,
  height: 0.824354657687991}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
