id: syn-4264
topology: ARM*2+BODY+BODY_LEGS+HEAD/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:60
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 60
nodes:
- {id: 0, label: ARM_B, length: 0.1469462875875359, volume: 0.11212432571281786, height: 0.7727272727272725}
- {id: 1, label: BODY_LEGS, length: 0.20127124758482012, volume: 0.5010274852298997,
  height: 0.5687499999999999}
- {id: 2, label: BODY_LEGS, length: 0.39656237065414973, volume: 0.1701772412021577,
  height: 0.16230158730158725}
- {id: 3, label: BODY, length: 0.029315465519796205, volume: 0.03621885435396865,
  height: 0.8125}
- {id: 4, label: HEAD, length: 0.0820773462267559, volume: 0.10942717698433083, height: 0.9187500000000001}
- {id: 5, label: ARM_A, length: 0.14382728242694212, volume: 0.07102491651682506,
  height: 0.7522727272727272}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [3, 4]
- [3, 5]
- [4, 5]
