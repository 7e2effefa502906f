id: syn-3791
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1230
nodes:
- {id: 0, label: ARM_A, length: 0.12910719403724846, volume: 0.09798763645929236,
  height: 0.7700617283950618}
- {id: 1, label: LEG_A, length: 0.22317751329096533, volume: 0.1370511640142049, height: 0.19682539682539682}
- {id: 2, label: BODY_LEGS, length: 0.19639663029534277, volume: 0.4222017624621859,
  height: 0.6180555555555555}
- {id: 3, label: UNLABELED, length: 0.02036596552796572, volume: 0.008943837958700511,
  height: 0.8209876543209877}
- {id: 4, label: HEAD, length: 0.07835951552850476, volume: 0.1085097987636459, height: 0.9228395061728395}
- {id: 5, label: LEG_B, length: 0.20658557338037234, volume: 0.12600289359463368,
  height: 0.20261437908496732}
- {id: 6, label: ARM_B, length: 0.14600760793960052, volume: 0.09930290674733655,
  height: 0.7518115942028982}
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
