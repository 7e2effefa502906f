id: syn-4656
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_05:645
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_05.bvh
  frame: 645
nodes:
- {id: 0, label: ARM_A, length: 0.1854359157179246, volume: 0.11048920549538417, height: 0.6728919071873231}
- {id: 1, label: HEAD_UPARM, length: 0.09004903214376692, volume: 0.17387511812168352,
  height: 0.8876705653021442}
- {id: 2, label: BODY, length: 0.02120878553395964, volume: 0.01991713309587846, height: 0.7445175438596491}
- {id: 3, label: LOWBODY, length: 0.06029718455931126, volume: 0.1253180199171331,
  height: 0.6447368421052632}
- {id: 4, label: LEG_B, length: 0.1743217211922657, volume: 0.10023987788035182, height: 0.26055372807017546}
- {id: 5, label: LEG_A, length: 0.26134486019632486, volume: 0.23660681834702335,
  height: 0.2793952967525196}
- {id: 6, label: ARM_B, length: 0.12997112428775395, volume: 0.10154830268227084,
  height: 0.6159420289855072}
- {id: 7, label: LEG_A, length: 0.07737137636869308, volume: 0.13200552446027478,
  height: 0.5097840755735493}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 5]
- [3, 6]
- [3, 7]
- [4, 6]
- [4, 7]
- [5, 7]
- [6, 7]
