id: syn-4283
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
- {id: 0, label: ARM_B, length: 0.1185628658961283, volume: 0.08319892473118279, height: 0.6947368421052633}
- {id: 1, label: ARM_A, length: 0.041192402997946354, volume: 0.0864247311827957,
  height: 0.7857142857142858}
- {id: 2, label: BODY, length: 0.06521100924455589, volume: 0.13413978494623657, height: 0.6705627705627707}
- {id: 3, label: HEAD, length: 0.09269542734112017, volume: 0.13991935483870968, height: 0.9142857142857144}
- {id: 4, label: LEG_B, length: 0.26629026969852904, volume: 0.24260752688172044,
  height: 0.27997835497835494}
- {id: 5, label: ARM_A, length: 0.14681320255274333, volume: 0.08225806451612903,
  height: 0.7465838509316771}
- {id: 6, label: LEG_A, length: 0.269234822268977, volume: 0.2314516129032258, height: 0.2921373200442967}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 4]
- [2, 6]
- [3, 5]
- [4, 6]
