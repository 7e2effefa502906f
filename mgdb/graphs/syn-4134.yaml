id: syn-4134
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:30
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 30
nodes:
- {id: 0, label: ARM_B, length: 0.19387705235108613, volume: 0.10553109521188773,
  height: 0.7367965367965368}
- {id: 1, label: BODY, length: 0.08658525409203492, volume: 0.20170610897083108, height: 0.6214285714285714}
- {id: 2, label: UNLABELED, length: 0.015611434791901708, volume: 0.008805723720418273,
  height: 0.7460317460317459}
- {id: 3, label: HEAD, length: 0.09263446613735285, volume: 0.12451843698403964, height: 0.8854341736694678}
- {id: 4, label: LEG_B, length: 0.21554612782463814, volume: 0.24683544303797472,
  height: 0.23877551020408166}
- {id: 5, label: LEG_A, length: 0.22811242160834241, volume: 0.2274353329664282, height: 0.2542124542124541}
- {id: 6, label: ARM_A, length: 0.16763324319464387, volume: 0.08516785910842048,
  height: 0.8539115646258502}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 6]
- [3, 6]
- [4, 5]
