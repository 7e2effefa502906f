id: syn-4024
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1170
nodes:
- {id: 0, label: ARM_B, length: 0.1593113684035503, volume: 0.09396236278097231, height: 0.9161735700197238}
- {id: 1, label: HEAD, length: 0.0738311728304455, volume: 0.10859905906952431, height: 0.9412393162393159}
- {id: 2, label: BODY, length: 0.03069930342472088, volume: 0.04495556717198119, height: 0.8525641025641025}
- {id: 3, label: LOWBODY, length: 0.08845479045189582, volume: 0.1675378985886043,
  height: 0.7307692307692307}
- {id: 4, label: ARM_A, length: 0.13602007758234255, volume: 0.13761108207004705,
  height: 0.7378298030471943}
- {id: 5, label: LEG_A, length: 0.2825629795309805, volume: 0.2399372713016205, height: 0.3205128205128205}
- {id: 6, label: LEG_A, length: 0.017065440204173, volume: 0.012937794040773656, height: 0.631054131054131}
- {id: 7, label: LEG_B, length: 0.21205486757189143, volume: 0.19445896497647674,
  height: 0.6067188983855649}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
- [4, 7]
- [5, 6]
- [6, 7]
