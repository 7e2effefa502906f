id: syn-4290
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 60
nodes:
- {id: 0, label: HEAD, length: 0.09260670925188988, volume: 0.12374802319451766, height: 0.9360599078341013}
- {id: 1, label: ARM_B, length: 0.15607713422678846, volume: 0.09146020031628888,
  height: 0.7809677419354838}
- {id: 2, label: ARM_A, length: 0.17978419883987493, volume: 0.1271744860305746, height: 0.7986972704714639}
- {id: 3, label: BODY, length: 0.1023767615985702, volume: 0.27372166578808643, height: 0.7021169354838709}
- {id: 4, label: LEG_B, length: 0.23635733769149098, volume: 0.19833948339483395,
  height: 0.2758478081058726}
- {id: 5, label: LEG_A, length: 0.23279785839138561, volume: 0.18555614127569847,
  height: 0.29032258064516125}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
