id: syn-3871
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:990
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 990
nodes:
- {id: 0, label: LEG_B, length: 0.22878314189923998, volume: 0.21608673726676753,
  height: 0.36026422764227645}
- {id: 1, label: LEG_A, length: 0.23639283144654447, volume: 0.21041351487644983,
  height: 0.3487103174603173}
- {id: 2, label: LOWBODY, length: 0.09561808569641506, volume: 0.251386787695411,
  height: 0.8606770833333333}
- {id: 3, label: ARM_B, length: 0.16595358488092438, volume: 0.09757942511346444,
  height: 0.7793209876543211}
- {id: 4, label: BODY, length: 0.015764595623250634, volume: 0.018028240040342914,
  height: 0.9189814814814815}
- {id: 5, label: ARM_A, length: 0.16313251529973732, volume: 0.08068582955118508,
  height: 0.7711004273504273}
- {id: 6, label: HEAD, length: 0.09435524515388821, volume: 0.12581946545637923, height: 0.950954861111111}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
- [4, 5]
- [4, 6]
- [5, 6]
