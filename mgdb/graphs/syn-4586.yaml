id: syn-4586
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1995
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1995
nodes:
- {id: 0, label: BODY_LEGS, length: 0.16171980321598264, volume: 0.3283272485894458,
  height: 0.611111111111111}
- {id: 1, label: LEG_B, length: 0.22045220953318195, volume: 0.1485230667109194, height: 0.20992063492063495}
- {id: 2, label: LEG_A, length: 0.2295237384333863, volume: 0.14586790574178563, height: 0.20370370370370375}
- {id: 3, label: ARM_A, length: 0.0417670451976049, volume: 0.06322602057749752, height: 0.8095238095238095}
- {id: 4, label: HEAD, length: 0.07536116579088095, volume: 0.13665781613010292, height: 0.9166666666666667}
- {id: 5, label: ARM_A, length: 0.12990126711404942, volume: 0.08903086624626619,
  height: 0.783179012345679}
- {id: 6, label: ARM_B, length: 0.14127477071491384, volume: 0.08836707600398276,
  height: 0.6693121693121692}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 6]
- [1, 2]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
