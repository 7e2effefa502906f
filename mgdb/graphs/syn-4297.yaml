id: syn-4297
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_06:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_06.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.1415274023232535, volume: 0.12115708911661692, height: 0.6830985915492958}
- {id: 1, label: LEG_B, length: 0.23051471561928538, volume: 0.14541445064210662,
  height: 0.24332662642521793}
- {id: 2, label: BODY_LEGS, length: 0.16106268110905891, volume: 0.35439097159164606,
  height: 0.6412363067292645}
- {id: 3, label: HEAD_UPARM, length: 0.0940805711287828, volume: 0.16720716046179787,
  height: 0.9144095341278441}
- {id: 4, label: LEG_A, length: 0.24020141859719993, volume: 0.13763133999221686,
  height: 0.22091810119979136}
- {id: 5, label: ARM_A, length: 0.13261321122241945, volume: 0.0741989881956155, height: 0.763380281690141}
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
