id: syn-4396
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1500
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1500
nodes:
- {id: 0, label: ARM_B, length: 0.1806849564051617, volume: 0.11763951250801798, height: 0.8645320197044336}
- {id: 1, label: HEAD, length: 0.0746867209174457, volume: 0.10147530468248879, height: 0.8628472222222223}
- {id: 2, label: ARM_A, length: 0.18061828786059875, volume: 0.07864015394483645,
  height: 0.8370455709165389}
- {id: 3, label: BODY_LEGS, length: 0.1266522504276702, volume: 0.36010262989095576,
  height: 0.5892857142857144}
- {id: 4, label: BODY, length: 0.014765492332743187, volume: 0.019884541372674792,
  height: 0.7526455026455027}
- {id: 5, label: LEG_B, length: 0.2115062675355953, volume: 0.15535599743425274, height: 0.2047038327526132}
- {id: 6, label: LEG_A, length: 0.2110860245207851, volume: 0.1669018601667736, height: 0.20528455284552843}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [5, 6]
