id: syn-3961
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3720
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3720
nodes:
- {id: 0, label: LEG_B, length: 0.23084303497832745, volume: 0.23769718214911686,
  height: 0.24910836762688607}
- {id: 1, label: LEG_A, length: 0.24445024098899382, volume: 0.24335984899555077,
  height: 0.25411522633744854}
- {id: 2, label: LOWBODY, length: 0.08112525349193012, volume: 0.19657543481191855,
  height: 0.611111111111111}
- {id: 3, label: ARM_B, length: 0.1595122673612271, volume: 0.08574895510314141, height: 0.8427069044352993}
- {id: 4, label: BODY, length: 0.013699426664258045, volume: 0.014965619522718078,
  height: 0.7160493827160492}
- {id: 5, label: HEAD, length: 0.09143477464673247, volume: 0.12363489281380612, height: 0.8271604938271605}
- {id: 6, label: ARM_A, length: 0.17893500186853112, volume: 0.09801806660374814,
  height: 0.8344907407407408}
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
