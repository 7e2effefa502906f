id: syn-3889
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:1440
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 1440
nodes:
- {id: 0, label: BODY_LEGS, length: 0.19964656292987998, volume: 0.49920697858842195,
  height: 0.5684931506849314}
- {id: 1, label: BODY_LEGS, length: 0.35978016465505447, volume: 0.1645519429024584,
  height: 0.14843925443521222}
- {id: 2, label: ARM_B, length: 0.1211680576863224, volume: 0.07229711868887127, height: 0.7118938899760818}
- {id: 3, label: BODY, length: 0.02208778746567736, volume: 0.01612476870208829, height: 0.8162100456621004}
- {id: 4, label: ARM_A, length: 0.21293200827735168, volume: 0.1147237642083003, height: 0.7555002075550021}
- {id: 5, label: HEAD, length: 0.08438541898571401, volume: 0.1330954269098599, height: 0.9238964992389651}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
