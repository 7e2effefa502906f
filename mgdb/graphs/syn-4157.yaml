id: syn-4157
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:750
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 750
nodes:
- {id: 0, label: ARM_A, length: 0.1660621907238875, volume: 0.09776688453159042, height: 0.853230769230769}
- {id: 1, label: HEAD, length: 0.07376915330279767, volume: 0.11070261437908498, height: 0.9349650349650347}
- {id: 2, label: BODY, length: 0.09351930456020538, volume: 0.21555010893246188, height: 0.7188644688644689}
- {id: 3, label: ARM_B, length: 0.16908702783379323, volume: 0.09640522875816994,
  height: 0.7196923076923076}
- {id: 4, label: LEG_A, length: 0.23514877643670068, volume: 0.24278322440087147,
  height: 0.4863478863478862}
- {id: 5, label: LEG_B, length: 0.26241354714261544, volume: 0.23679193899782136,
  height: 0.2869463869463868}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
