id: syn-3754
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_01:150
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_01.bvh
  frame: 150
nodes:
- {id: 0, label: LEG_B, length: 0.24975024736374482, volume: 0.22932281393819856,
  height: 0.26707818930041144}
- {id: 1, label: ARM_B, length: 0.14791031265813342, volume: 0.11452991452991453,
  height: 0.7327898550724635}
- {id: 2, label: BODY, length: 0.09766008685444075, volume: 0.2064431295200526, height: 0.6873553240740741}
- {id: 3, label: HEAD, length: 0.09469633205062954, volume: 0.12807363576594344, height: 0.9023148148148149}
- {id: 4, label: LEG_A, length: 0.2708517563886012, volume: 0.23300460223537148, height: 0.26635145784081943}
- {id: 5, label: ARM_A, length: 0.1391312646844502, volume: 0.0886259040105194, height: 0.7387152777777778}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
