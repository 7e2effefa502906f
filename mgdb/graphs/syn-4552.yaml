id: syn-4552
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 05_06:375
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_06.bvh
  frame: 375
nodes:
- {id: 0, label: ARM_B, length: 0.18415236595690904, volume: 0.12280093595632204,
  height: 0.7669330289193304}
- {id: 1, label: BODY_LEGS, length: 0.198250818646955, volume: 0.4635583672761938,
  height: 0.5616438356164384}
- {id: 2, label: BODY, length: 0.030246272137295138, volume: 0.031198544067943496,
  height: 0.8073059360730593}
- {id: 3, label: HEAD, length: 0.07338977511422015, volume: 0.11508796256174711, height: 0.9178082191780823}
- {id: 4, label: ARM_A, length: 0.1759872996121222, volume: 0.07426986740618771, height: 0.8533739218670725}
- {id: 5, label: LEG_B, length: 0.16765991241165018, volume: 0.100181991507063, height: 0.16506003720615592}
- {id: 6, label: LEG_A, length: 0.1703135561208484, volume: 0.09290233122454286, height: 0.17140850017562348}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [3, 4]
- [5, 6]
