id: syn-3864
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:690
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 690
nodes:
- {id: 0, label: LEG_A, length: 0.0518540926357233, volume: 0.013541397988135155,
  height: 0.24646892655367222}
- {id: 1, label: BODY_LEGS, length: 0.20188565599395333, volume: 0.48968274438999226,
  height: 0.5744031346819753}
- {id: 2, label: BODY_LEGS, length: 0.19418869025818777, volume: 0.14469950993035852,
  height: 0.1352401129943503}
- {id: 3, label: LEG_B, length: 0.048223321765303535, volume: 0.028114521537271085,
  height: 0.24646892655367222}
- {id: 4, label: ARM_A, length: 0.22051368241700411, volume: 0.11323188031983493,
  height: 0.6886917372881355}
- {id: 5, label: ARM_B, length: 0.19508014128793857, volume: 0.09504771730719629,
  height: 0.7059624697336561}
- {id: 6, label: HEAD, length: 0.08825441564188931, volume: 0.11568222852721176, height: 0.9046610169491524}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [4, 5]
- [4, 6]
- [5, 6]
