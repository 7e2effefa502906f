id: syn-4325
topology: ARM*2+BODY_UPARM+HEAD_BODY_UPARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 06_10:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_10.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_B, length: 0.2822227968235973, volume: 0.22281199851870137, height: 0.276179604261796}
- {id: 1, label: LEG_A, length: 0.2899194479374521, volume: 0.23305764720404887, height: 0.27047349612864796}
- {id: 2, label: ARM_B, length: 0.11022371832411214, volume: 0.08838415010492531,
  height: 0.5847031963470319}
- {id: 3, label: BODY_UPARM, length: 0.08477345946045235, volume: 0.15158622392297244,
  height: 0.6844924481910784}
- {id: 4, label: ARM_A, length: 0.12454773646744352, volume: 0.09764226638686581,
  height: 0.6772410478250419}
- {id: 5, label: HEAD_BODY_UPARMS, length: 0.10831284098694259, volume: 0.20651771386248607,
  height: 0.889873757722267}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [3, 4]
- [3, 5]
- [4, 5]
