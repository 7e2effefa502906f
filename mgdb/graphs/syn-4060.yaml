id: syn-4060
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2250
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2250
nodes:
- {id: 0, label: LEG_B, length: 0.2575959302113793, volume: 0.24770521898767373, height: 0.2675408327582241}
- {id: 1, label: ARM_B, length: 0.15594830546197974, volume: 0.1018882769472856, height: 0.8058239398819109}
- {id: 2, label: HEAD, length: 0.09316980543851142, volume: 0.1252294781012326, height: 0.8544330775788576}
- {id: 3, label: BODY, length: 0.08465542263677352, volume: 0.1907946498819827, height: 0.6165458937198067}
- {id: 4, label: LEG_A, length: 0.24767653902136333, volume: 0.24232887490165222,
  height: 0.2641975308641974}
- {id: 5, label: ARM_A, length: 0.16095399722999282, volume: 0.0920535011801731, height: 0.8377061469265368}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
