id: syn-4532
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:915
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 915
nodes:
- {id: 0, label: ARM_B, length: 0.16726146868296612, volume: 0.09939094359608086,
  height: 0.779166666666667}
- {id: 1, label: HEAD, length: 0.0848103947677131, volume: 0.12419454497307794, height: 0.8182291666666667}
- {id: 2, label: BODY, length: 0.02313039027997983, volume: 0.021449377703239476,
  height: 0.69375}
- {id: 3, label: LEG_B, length: 0.19372895428965387, volume: 0.1717715597140083, height: 0.20625}
- {id: 4, label: BODY_LEGS, length: 0.12222436737740584, volume: 0.3081472327654691,
  height: 0.5378968253968255}
- {id: 5, label: LEG_A, length: 0.19091324020203415, volume: 0.16735810751169564,
  height: 0.23629032258064517}
- {id: 6, label: ARM_A, length: 0.2179311844002472, volume: 0.10768823373642862, height: 0.8326822916666667}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
