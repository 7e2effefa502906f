id: syn-4292
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:240
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 240
nodes:
- {id: 0, label: ARM_B, length: 0.15481069995985705, volume: 0.1090570554595026, height: 0.7360159817351598}
- {id: 1, label: HEAD, length: 0.09868670602614514, volume: 0.15986168373453918, height: 0.909491193737769}
- {id: 2, label: LEG_B, length: 0.22788948420338795, volume: 0.16957042159861688,
  height: 0.2343987823439878}
- {id: 3, label: BODY, length: 0.13844166146097533, volume: 0.30828567628674025, height: 0.6443792128723634}
- {id: 4, label: ARM_A, length: 0.17955220365797922, volume: 0.0924325043223833, height: 0.7399894625922024}
- {id: 5, label: LEG_A, length: 0.2006192446916552, volume: 0.16079265859821787, height: 0.2672575879666935}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
