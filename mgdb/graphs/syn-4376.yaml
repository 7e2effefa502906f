id: syn-4376
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:900
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 900
nodes:
- {id: 0, label: BODY, length: 0.013604525585542308, volume: 0.02212732919254658,
  height: 0.7146464646464645}
- {id: 1, label: HEAD, length: 0.07822600536548878, volume: 0.11050724637681159, height: 0.8125}
- {id: 2, label: ARM_B, length: 0.17660543623055228, volume: 0.0878623188405797, height: 0.8508064516129031}
- {id: 3, label: ARM_A, length: 0.1903410791900466, volume: 0.10287267080745341, height: 0.7578053259871442}
- {id: 4, label: LEG_A, length: 0.20673023814919309, volume: 0.15437370600414077,
  height: 0.18929924242424243}
- {id: 5, label: BODY_LEGS, length: 0.11727386766006691, volume: 0.3576604554865424,
  height: 0.5568181818181818}
- {id: 6, label: LEG_B, length: 0.21721884781911002, volume: 0.16459627329192544,
  height: 0.18055555555555552}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [3, 5]
- [4, 5]
- [4, 6]
- [5, 6]
