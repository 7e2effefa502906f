id: syn-4347
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 300
nodes:
- {id: 0, label: ARM_B, length: 0.14656892392508125, volume: 0.08417102265111914,
  height: 0.7802020202020202}
- {id: 1, label: LEG_B, length: 0.24254730421998588, volume: 0.2354912210159496, height: 0.2675555555555555}
- {id: 2, label: LOWBODY, length: 0.0904407282713311, volume: 0.2160568288433186,
  height: 0.6666666666666666}
- {id: 3, label: BODY, length: 0.02181976485110456, volume: 0.015011392574721887,
  height: 0.7944444444444444}
- {id: 4, label: HEAD, length: 0.07607728199867929, volume: 0.11861680739847205, height: 0.9126984126984127}
- {id: 5, label: LEG_A, length: 0.24440452826050205, volume: 0.2388419782870929, height: 0.26785185185185173}
- {id: 6, label: ARM_A, length: 0.17814146847331594, volume: 0.09181074922932582,
  height: 0.7431111111111113}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
