id: syn-4454
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_32:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_32.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.17087180772560243, volume: 0.08073371599700525,
  height: 0.6497336377473364}
- {id: 1, label: BODY, length: 0.021113193501939246, volume: 0.012353381582231098,
  height: 0.7671232876712328}
- {id: 2, label: HEAD, length: 0.0928428561080299, volume: 0.1382580484152733, height: 0.896689497716895}
- {id: 3, label: BODY_LEGS, length: 0.18898096218809035, volume: 0.444472173696032,
  height: 0.5482601165170838}
- {id: 4, label: LEG_B, length: 0.19065359680096186, volume: 0.11155477913651111,
  height: 0.1662730278696268}
- {id: 5, label: ARM_A, length: 0.14959951291155685, volume: 0.11267781382580486,
  height: 0.6809879618098795}
- {id: 6, label: LEG_A, length: 0.18593807076381946, volume: 0.09995008734714252,
  height: 0.1727005870841487}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
