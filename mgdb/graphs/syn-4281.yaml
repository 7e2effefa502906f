id: syn-4281
topology: ARM*2+BODY+BODY_LEGS+HEAD_BODY_UPARMS/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:570
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 570
nodes:
- {id: 0, label: ARM_B, length: 0.14382648359663835, volume: 0.0702020202020202, height: 0.6706412294647588}
- {id: 1, label: BODY_LEGS, length: 0.4867908977561325, volume: 0.6090909090909091,
  height: 0.36525999683894417}
- {id: 2, label: BODY, length: 0.022559523995554505, volume: 0.018055555555555557,
  height: 0.7687687687687687}
- {id: 3, label: HEAD_BODY_UPARMS, length: 0.14403231870660385, volume: 0.20795454545454545,
  height: 0.891891891891892}
- {id: 4, label: ARM_A, length: 0.2027907759450708, volume: 0.0946969696969697, height: 0.6978378378378378}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
