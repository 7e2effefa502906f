id: syn-0438
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_A, length: 0.18633708262839221, volume: 0.1128747795414462, height: 0.7046173308032889}
- {id: 1, label: LEG_B, length: 0.26795624036868937, volume: 0.2571649029982363, height: 0.28313725490196084}
- {id: 2, label: BODY, length: 0.0851072969880094, volume: 0.18540564373897708, height: 0.5946778711484595}
- {id: 3, label: LEG_A, length: 0.24941150756648287, volume: 0.21197089947089945,
  height: 0.2588235294117647}
- {id: 4, label: HEAD_UPARM, length: 0.1605714054028446, volume: 0.2294973544973545,
  height: 0.8174836601307189}
- {id: 5, label: UNLABELED, length: 0.021976341369990347, volume: 0.0015432098765432098,
  height: 0.9764705882352941}
- {id: 6, label: UNLABELED, length: 0.02864012567559119, volume: 0.0015432098765432098,
  height: 0.9576470588235294}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
