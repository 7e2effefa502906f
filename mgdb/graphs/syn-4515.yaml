id: syn-4515
topology: ARM+BODY_UPARM+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2535
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2535
nodes:
- {id: 0, label: LOWARM_A, length: 0.10196738933780403, volume: 0.09868421052631578,
  height: 0.5918367346938777}
- {id: 1, label: LEG_A, length: 0.2783131743778039, volume: 0.20684210526315788, height: 0.2591362126245847}
- {id: 2, label: UNLABELED, length: 0.01524023434199973, volume: 0.00631578947368421,
  height: 0.5714285714285714}
- {id: 3, label: BODY_UPARM, length: 0.0969843296535398, volume: 0.16342105263157894,
  height: 0.6785714285714286}
- {id: 4, label: HEAD_UPARM, length: 0.10354753117603475, volume: 0.1907017543859649,
  height: 0.8857142857142858}
- {id: 5, label: LEG_B, length: 0.26439866431237924, volume: 0.2336842105263158, height: 0.3124060150375939}
- {id: 6, label: ARM_A, length: 0.13954867680043864, volume: 0.10035087719298245,
  height: 0.7007518796992483}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
