id: syn-4155
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:480
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 480
nodes:
- {id: 0, label: ARM_B, length: 0.2051499459471173, volume: 0.11299285525271235, height: 0.7646507266760432}
- {id: 1, label: BODY_LEGS, length: 0.1334197964896462, volume: 0.3437417306165652,
  height: 0.5763009845288325}
- {id: 2, label: LEG_B, length: 0.19201368924384357, volume: 0.15771368086795448,
  height: 0.21518987341772153}
- {id: 3, label: BODY, length: 0.018422825488863738, volume: 0.017729558084149246,
  height: 0.7482419127988746}
- {id: 4, label: HEAD, length: 0.07960736819769866, volume: 0.11669753903148981, height: 0.8604781997187058}
- {id: 5, label: LEG_A, length: 0.20006397586270216, volume: 0.1619476051865573, height: 0.2439585730724971}
- {id: 6, label: ARM_A, length: 0.17132239877012836, volume: 0.08917703096057158,
  height: 0.8927296332359621}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
