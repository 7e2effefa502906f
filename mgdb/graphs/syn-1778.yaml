id: syn-1778
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: legs_together_a~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: legs_together
  seed: 1
  index: 0
  pose: legs_together_a
  jitter_deg: 10.0
nodes:
- {id: 0, label: ARM_B, length: 0.2012183272242197, volume: 0.12597082780829702, height: 0.8276497695852538}
- {id: 1, label: BODY_LEGS, length: 0.23618719464347948, volume: 0.5212161394203448,
  height: 0.5436090225563909}
- {id: 2, label: HEAD, length: 0.08180942551598988, volume: 0.11640462208751659, height: 0.9131868131868132}
- {id: 3, label: ARM_A, length: 0.19766631872667478, volume: 0.08988444781208563,
  height: 0.6807881773399016}
- {id: 4, label: LEG_B, length: 0.13694462936111304, volume: 0.07255161962492897,
  height: 0.1322981366459627}
- {id: 5, label: LEG_A, length: 0.1461741045285231, volume: 0.07397234324682705, height: 0.12678571428571428}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 3]
- [4, 5]
