id: syn-3947
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3300
nodes:
- {id: 0, label: LEG_B, length: 0.243940064784494, volume: 0.233217815428058, height: 0.26545864045864037}
- {id: 1, label: LOWBODY, length: 0.08628983063379747, volume: 0.19638043896804003,
  height: 0.6621621621621622}
- {id: 2, label: LEG_A, length: 0.26552746019508994, volume: 0.22025413939160568,
  height: 0.2645372645372645}
- {id: 3, label: ARM_B, length: 0.1386876437982255, volume: 0.10422282120395326, height: 0.7084357084357087}
- {id: 4, label: BODY, length: 0.017893406706584226, volume: 0.015145680913874983,
  height: 0.7837837837837838}
- {id: 5, label: ARM_A, length: 0.15512905257216075, volume: 0.09613656783468102,
  height: 0.6327927927927928}
- {id: 6, label: HEAD, length: 0.09253254130964807, volume: 0.13464253625978692, height: 0.9048048048048049}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
