id: syn-4263
topology: ARM*2+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.1531678924080797, volume: 0.10613598673300167, height: 0.7659259259259258}
- {id: 1, label: BODY_LEGS, length: 0.23187466306578927, volume: 0.5236637326189566,
  height: 0.5805634694523583}
- {id: 2, label: BODY_LEGS, length: 0.3930353335214054, volume: 0.17157800739890294,
  height: 0.1577932098765432}
- {id: 3, label: HEAD, length: 0.07315216914919846, volume: 0.09899221839520347, height: 0.9188712522045855}
- {id: 4, label: ARM_A, length: 0.14876994185552714, volume: 0.09963005485393546,
  height: 0.758990874932904}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
