id: syn-4145
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.19392769480173172, volume: 0.09241511500547646,
  height: 0.7370248538011694}
- {id: 1, label: BODY, length: 0.09063467477580374, volume: 0.21139101861993428, height: 0.6130756578947367}
- {id: 2, label: HEAD, length: 0.07165550594348666, volume: 0.12075575027382257, height: 0.8341165413533834}
- {id: 3, label: LEG_B, length: 0.2352758940702275, volume: 0.23795180722891568, height: 0.2399020807833537}
- {id: 4, label: ARM_A, length: 0.185847964223557, volume: 0.10501095290251916, height: 0.8604809437386569}
- {id: 5, label: LEG_A, length: 0.22265826618519338, volume: 0.23247535596933186,
  height: 0.27327935222672056}
edges:
- [0, 1]
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
