id: syn-4624
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2445
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2445
nodes:
- {id: 0, label: LEG_A, length: 0.09991866056663011, volume: 0.05317962067683153,
  height: 0.11369047619047618}
- {id: 1, label: LEG_B, length: 0.10048250211886699, volume: 0.1138713276310896, height: 0.36875}
- {id: 2, label: UNLABELED, length: 0.024834631038044556, volume: 0.008255857195983636,
  height: 0.22500000000000003}
- {id: 3, label: LEG_A, length: 0.13995989661939426, volume: 0.15053923391595386,
  height: 0.362}
- {id: 4, label: LEG_B, length: 0.04331365422289242, volume: 0.011602826329490515,
  height: 0.15625000000000006}
- {id: 5, label: BODY_LEGS, length: 0.1265268366957423, volume: 0.3245072517664559,
  height: 0.6440972222222222}
- {id: 6, label: BODY, length: 0.0252701826823814, volume: 0.039717367050948305, height: 0.8241666666666666}
- {id: 7, label: ARM_A, length: 0.1753667622327942, volume: 0.07385645221271847, height: 0.7731617647058826}
- {id: 8, label: HEAD, length: 0.07036031530949063, volume: 0.11320193380438824, height: 0.925}
- {id: 9, label: ARM_B, length: 0.1939665585137632, volume: 0.11126812941613981, height: 0.7570238095238095}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [5, 6]
- [5, 9]
- [6, 7]
- [6, 8]
- [6, 9]
- [7, 8]
