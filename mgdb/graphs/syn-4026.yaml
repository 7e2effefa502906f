id: syn-4026
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1050
nodes:
- {id: 0, label: LEG_B, length: 0.13560179823595653, volume: 0.14642348984607426,
  height: 0.30502860584161395}
- {id: 1, label: LEG_A, length: 0.0903418923041885, volume: 0.03350148751778554, height: 0.05595408895265424}
- {id: 2, label: LOWBODY, length: 0.13048601182939656, volume: 0.3073341094295693,
  height: 0.5975609756097561}
- {id: 3, label: ARM_B, length: 0.1905676257495392, volume: 0.09545983701979047, height: 0.8647103658536585}
- {id: 4, label: BODY, length: 0.015817965120989052, volume: 0.01823826154443151,
  height: 0.7425474254742548}
- {id: 5, label: LEG_A, length: 0.1925094135154852, volume: 0.19337731212003623, height: 0.289159891598916}
- {id: 6, label: HEAD, length: 0.07294134372041808, volume: 0.11085241236580003, height: 0.8292682926829268}
- {id: 7, label: ARM_A, length: 0.17173394952402674, volume: 0.09481309015651275,
  height: 0.6588269454123113}
edges:
- [0, 1]
- [0, 2]
- [0, 5]
- [1, 5]
- [2, 4]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 6]
- [4, 6]
- [4, 7]
