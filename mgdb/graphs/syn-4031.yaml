id: syn-4031
topology: ARM+BODY+BODY_ARM+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1200
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1200
nodes:
- {id: 0, label: ARM_A, length: 0.15956087512157233, volume: 0.053734061930783235,
  height: 0.874074074074074}
- {id: 1, label: HEAD, length: 0.045000995800756415, volume: 0.09146500130106686,
  height: 0.8458333333333334}
- {id: 2, label: BODY, length: 0.059644447483169494, volume: 0.0994015092375748, height: 0.7870370370370372}
- {id: 3, label: LOWBODY, length: 0.10237915889656082, volume: 0.1916471506635441,
  height: 0.6309895833333334}
- {id: 4, label: LEG_B, length: 0.23405364374156004, volume: 0.21571688784803536,
  height: 0.26249999999999996}
- {id: 5, label: LEG_A, length: 0.25152140696997527, volume: 0.19750195160031225,
  height: 0.41636904761904764}
- {id: 6, label: BODY_ARM, length: 0.14783947198640565, volume: 0.15053343741868333,
  height: 0.6547101449275362}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
