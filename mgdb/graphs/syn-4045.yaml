id: syn-4045
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1800
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1800
nodes:
- {id: 0, label: ARM_B, length: 0.14693421794455708, volume: 0.07267476837925642,
  height: 0.7312661498708009}
- {id: 1, label: BODY, length: 0.0242568448865118, volume: 0.035134159547587536, height: 0.558139534883721}
- {id: 2, label: HEAD, length: 0.07049503202001563, volume: 0.10480086632174228, height: 0.755813953488372}
- {id: 3, label: LEG_B, length: 0.2252555467350649, volume: 0.2225965587775238, height: 0.11498708010335917}
- {id: 4, label: LOWBODY, length: 0.07330686991146063, volume: 0.18529659487426306,
  height: 0.37119856887298747}
- {id: 5, label: LOWBODY, length: 0.06797539747296107, volume: 0.06834315966791, height: 0.3265503875968992}
- {id: 6, label: ARM_A, length: 0.16881280936530066, volume: 0.0868728191553363, height: 0.7643410852713177}
- {id: 7, label: LEG_A, length: 0.2229632816641283, volume: 0.2242810732763807, height: 0.1533261222282315}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
