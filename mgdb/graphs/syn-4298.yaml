id: syn-4298
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_08:300
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_08.bvh
  frame: 300
nodes:
- {id: 0, label: HEAD, length: 0.09467732649896275, volume: 0.14444151043041983, height: 0.909970238095238}
- {id: 1, label: ARM_A, length: 0.11939550496553893, volume: 0.09057301293900184,
  height: 0.7379385964912278}
- {id: 2, label: BODY, length: 0.019321370720069217, volume: 0.013467124372854501,
  height: 0.798611111111111}
- {id: 3, label: ARM_B, length: 0.1788628795289226, volume: 0.11882756799577501, height: 0.6869419642857142}
- {id: 4, label: LOWBODY, length: 0.06190840235019626, volume: 0.13321890678637444,
  height: 0.7234375}
- {id: 5, label: LEG_A, length: 0.27481862836378557, volume: 0.24821758648006337,
  height: 0.30740489130434767}
- {id: 6, label: LEG_B, length: 0.25101588757252463, volume: 0.25125429099551094,
  height: 0.35156249999999994}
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
