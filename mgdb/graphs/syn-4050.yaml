id: syn-4050
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1770
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1770
nodes:
- {id: 0, label: ARM_B, length: 0.16893098194417477, volume: 0.07344835849508748,
  height: 0.7112788835506749}
- {id: 1, label: LEG_B, length: 0.19293081319392963, volume: 0.14390127006949438,
  height: 0.09537140724150801}
- {id: 2, label: BODY, length: 0.02023505086498763, volume: 0.02743829379343398, height: 0.5017730496453902}
- {id: 3, label: HEAD, length: 0.06519818032092686, volume: 0.1022046489336209, height: 0.6904761904761906}
- {id: 4, label: LEG_A, length: 0.04319235976667237, volume: 0.03235082674335011,
  height: 0.2553191489361702}
- {id: 5, label: LEG_B, length: 0.019945407507137983, volume: 0.029115744069015098,
  height: 0.1719858156028369}
- {id: 6, label: BODY_LEGS, length: 0.12460883026846374, volume: 0.38389647735442134,
  height: 0.23858156028368796}
- {id: 7, label: ARM_A, length: 0.17969441732991875, volume: 0.09980829139707645,
  height: 0.737171464330413}
- {id: 8, label: LEG_A, length: 0.18526395880378835, volume: 0.10783608914450037,
  height: 0.13534278959810878}
edges:
- [0, 2]
- [0, 3]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 6]
- [2, 7]
- [4, 5]
- [4, 8]
- [5, 6]
- [5, 8]
- [6, 7]
