id: syn-4388
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1530
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1530
nodes:
- {id: 0, label: LEG_B, length: 0.2500488081373478, volume: 0.25155732273028497, height: 0.26764539808018056}
- {id: 1, label: ARM_B, length: 0.1693455615923317, volume: 0.092909211398277, height: 0.7723083368244654}
- {id: 2, label: HEAD, length: 0.08164857338232523, volume: 0.11464546056991384, height: 0.8957219251336896}
- {id: 3, label: LEG_A, length: 0.2525101458492308, volume: 0.2341948310139165, height: 0.25730519480519476}
- {id: 4, label: BODY, length: 0.09100496542359407, volume: 0.2202783300198807, height: 0.6691919191919191}
- {id: 5, label: ARM_A, length: 0.15544194561517047, volume: 0.08641484426772697,
  height: 0.7509990009990009}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
