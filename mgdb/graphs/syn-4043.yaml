id: syn-4043
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1560
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1560
nodes:
- {id: 0, label: ARM_B, length: 0.16041478016858843, volume: 0.08264058679706601,
  height: 0.8249417249417251}
- {id: 1, label: BODY, length: 0.01642924952872076, volume: 0.01613691931540342, height: 0.6949494949494951}
- {id: 2, label: HEAD, length: 0.0818952901537203, volume: 0.1056234718826406, height: 0.8541414141414142}
- {id: 3, label: BODY_LEGS, length: 0.14236555395452835, volume: 0.37371638141809294,
  height: 0.45734265734265733}
- {id: 4, label: LEG_B, length: 0.20994678349042062, volume: 0.17224938875305623,
  height: 0.20588235294117652}
- {id: 5, label: ARM_A, length: 0.181909748542006, volume: 0.09425427872860635, height: 0.8220779220779221}
- {id: 6, label: LEG_A, length: 0.20703859416201556, volume: 0.15537897310513446,
  height: 0.18701298701298702}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
