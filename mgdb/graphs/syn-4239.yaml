id: syn-4239
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_08:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_08.bvh
  frame: 60
nodes:
- {id: 0, label: HEAD, length: 0.10275580718324893, volume: 0.1182201158504476, height: 0.8982263513513512}
- {id: 1, label: ARM_B, length: 0.23410780599718456, volume: 0.1083464981569247, height: 0.7542792792792792}
- {id: 2, label: BODY_LEGS, length: 0.4479744468800163, volume: 0.6699578725645076,
  height: 0.37347428073234523}
- {id: 3, label: ARM_A, length: 0.21516193993955018, volume: 0.10347551342812006,
  height: 0.8559285091543156}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
