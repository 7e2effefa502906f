id: syn-4060
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:2070
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 2070
nodes:
- {id: 0, label: LEG_B, length: 0.17314739016416048, volume: 0.09275824041171424,
  height: 0.14517304189435332}
- {id: 1, label: LEG_A, length: 0.03584631354659578, volume: 0.026467344688150964,
  height: 0.2146760343481655}
- {id: 2, label: LEG_B, length: 0.026380562340144062, volume: 0.036270064943021686,
  height: 0.29071038251366116}
- {id: 3, label: ARM_B, length: 0.18736457857641203, volume: 0.09949761058693787,
  height: 0.7830279652844745}
- {id: 4, label: BODY_LEGS, length: 0.12986644474414094, volume: 0.35841195931871095,
  height: 0.42875157629255983}
- {id: 5, label: BODY, length: 0.011952553707420453, volume: 0.010170322264428378,
  height: 0.6393442622950819}
- {id: 6, label: HEAD, length: 0.0755339147427135, volume: 0.10476657272393089, height: 0.7599531615925059}
- {id: 7, label: LEG_A, length: 0.20974446229714977, volume: 0.1815953927214802, height: 0.21124121779859487}
- {id: 8, label: ARM_A, length: 0.1501637798812631, volume: 0.09006249234162479, height: 0.7757611241217799}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 7]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 7]
- [5, 6]
- [5, 8]
- [6, 8]
