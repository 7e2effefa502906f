id: syn-1876
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19767152762660903, volume: 0.13606990079184492,
  height: 0.883186705767351}
- {id: 1, label: LEG_B, length: 0.23240640947706978, volume: 0.26194593610630745,
  height: 0.24822974036191975}
- {id: 2, label: BODY, length: 0.06912651471885792, volume: 0.15773186493128244, height: 0.5817204301075268}
- {id: 3, label: HEAD, length: 0.07455342284254048, volume: 0.06935469190861927, height: 0.8376344086021505}
- {id: 4, label: LEG_A, length: 0.22857059770831373, volume: 0.24993173750796396,
  height: 0.2427035330261137}
- {id: 5, label: ARM_A, length: 0.19767152762660903, volume: 0.12496586875398198,
  height: 0.883186705767351}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
