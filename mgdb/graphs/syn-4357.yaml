id: syn-4357
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:600
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 600
nodes:
- {id: 0, label: ARM_A, length: 0.1521120453378459, volume: 0.07083556507766471, height: 0.8926222222222223}
- {id: 1, label: BODY, length: 0.019551303360859057, volume: 0.025575790037493308,
  height: 0.7955555555555555}
- {id: 2, label: LOWBODY, length: 0.07508132233473873, volume: 0.20527584359935727,
  height: 0.6733333333333333}
- {id: 3, label: HEAD, length: 0.07659133215472731, volume: 0.12064809855382967, height: 0.909206349206349}
- {id: 4, label: ARM_B, length: 0.16531742286550902, volume: 0.09641135511515803,
  height: 0.8579310344827586}
- {id: 5, label: LEG_B, length: 0.2637760833553362, volume: 0.25013390465988217, height: 0.2579591836734694}
- {id: 6, label: LEG_A, length: 0.24757049059098385, volume: 0.2311194429566149, height: 0.27007092198581545}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
- [2, 5]
- [2, 6]
- [5, 6]
