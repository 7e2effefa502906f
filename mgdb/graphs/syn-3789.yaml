id: syn-3789
topology: ARM+BODY+BODY_LEGS+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:1170
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 1170
nodes:
- {id: 0, label: ARM_A, length: 0.18060380479101085, volume: 0.11088109716651572,
  height: 0.7169625246548325}
- {id: 1, label: BODY, length: 0.03686080555554456, volume: 0.048777332125760124,
  height: 0.7756410256410255}
- {id: 2, label: HEAD_UPARM, length: 0.10254971819443116, volume: 0.17026782248673825,
  height: 0.9038461538461537}
- {id: 3, label: LEG_A, length: 0.2178311987876278, volume: 0.1380514943718463, height: 0.1959237343852728}
- {id: 4, label: BODY_LEGS, length: 0.1565609476601048, volume: 0.33613662828308966,
  height: 0.5897435897435896}
- {id: 5, label: LEG_B, length: 0.21757535011661774, volume: 0.1381808772156812, height: 0.2194139194139194}
- {id: 6, label: LOWARM_A, length: 0.08801817489466307, volume: 0.057704748350368734,
  height: 0.6775147928994084}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [4, 6]
