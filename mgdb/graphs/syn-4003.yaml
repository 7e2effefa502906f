id: syn-4003
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:540
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 540
nodes:
- {id: 0, label: LEG_B, length: 0.24384658921416205, volume: 0.21610573647635917,
  height: 0.2986111111111111}
- {id: 1, label: LEG_A, length: 0.24645806886208033, volume: 0.2524867148112822, height: 0.368421052631579}
- {id: 2, label: BODY, length: 0.09250509173010985, volume: 0.19484943452786485, height: 0.6884920634920635}
- {id: 3, label: ARM_B, length: 0.1536214139620886, volume: 0.10192124267611391, height: 0.7599999999999999}
- {id: 4, label: ARM_A, length: 0.1719788833997136, volume: 0.10451015124676387, height: 0.6907051282051281}
- {id: 5, label: HEAD, length: 0.09158995283184564, volume: 0.13012672026161604, height: 0.901851851851852}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 5]
- [4, 5]
