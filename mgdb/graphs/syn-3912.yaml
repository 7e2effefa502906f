id: syn-3912
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 2250
nodes:
- {id: 0, label: ARM_A, length: 0.19044052599069436, volume: 0.10357764973871098,
  height: 0.7405017921146954}
- {id: 1, label: LEG_A, length: 0.24974141292663707, volume: 0.25338335789896826,
  height: 0.26277777777777783}
- {id: 2, label: LOWBODY, length: 0.07644579762512893, volume: 0.18156237438027606,
  height: 0.6672592592592593}
- {id: 3, label: LEG_B, length: 0.2516097160349741, volume: 0.23516012327482247, height: 0.2895652173913044}
- {id: 4, label: BODY, length: 0.019236427223254506, volume: 0.020635133324400378,
  height: 0.7922222222222222}
- {id: 5, label: HEAD, length: 0.0825855414606576, volume: 0.11818303631247488, height: 0.9066666666666666}
- {id: 6, label: ARM_B, length: 0.12994057873865333, volume: 0.08749832507034705,
  height: 0.716825396825397}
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
