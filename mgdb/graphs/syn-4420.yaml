id: syn-4420
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:2490
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 2490
nodes:
- {id: 0, label: BODY_ARM, length: 0.10639667311115855, volume: 0.26030059600932887,
  height: 0.69281045751634}
- {id: 1, label: HEAD_UPARM, length: 0.10024282459979918, volume: 0.14369007514900234,
  height: 0.9}
- {id: 2, label: ARM_A, length: 0.20087308664496342, volume: 0.09691629955947137,
  height: 0.773827160493827}
- {id: 3, label: LEG_A, length: 0.30082215915019267, volume: 0.2614667012179321, height: 0.29374677002583965}
- {id: 4, label: LEG_B, length: 0.29166525649388614, volume: 0.23762632806426537,
  height: 0.2806913580246912}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
