id: syn-4234
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 780
nodes:
- {id: 0, label: ARM_B, length: 0.1748030645149253, volume: 0.09915371984337502, height: 0.6673387096774194}
- {id: 1, label: HEAD, length: 0.0930174159992314, volume: 0.11380573449538968, height: 0.8999999999999999}
- {id: 2, label: LOWBODY, length: 0.12867597142989218, volume: 0.33383857521788557,
  height: 0.63125}
- {id: 3, label: LEG_B, length: 0.20909268774964784, volume: 0.16357206012378428,
  height: 0.24375}
- {id: 4, label: BODY, length: 0.012053171180694664, volume: 0.014904635594290769,
  height: 0.7875}
- {id: 5, label: LEG_A, length: 0.21575705810162088, volume: 0.16091954022988508,
  height: 0.2625}
- {id: 6, label: ARM_A, length: 0.16660063102398776, volume: 0.11380573449538968,
  height: 0.6775}
edges:
- [0, 2]
- [0, 4]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
- [4, 6]
