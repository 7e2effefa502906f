id: syn-4020
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1050
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1050
nodes:
- {id: 0, label: LEG_B, length: 0.2535430068841491, volume: 0.24507005708354956, height: 0.25275997150997154}
- {id: 1, label: BODY, length: 0.08340247891870131, volume: 0.16696938245978205, height: 0.6413543721236028}
- {id: 2, label: ARM_B, length: 0.19434810227802868, volume: 0.10210171250648677,
  height: 0.8487179487179489}
- {id: 3, label: LEG_A, length: 0.21850941098350324, volume: 0.26712506486766996,
  height: 0.34024635495223726}
- {id: 4, label: HEAD, length: 0.08560134014125995, volume: 0.1264919564089258, height: 0.8260073260073261}
- {id: 5, label: ARM_A, length: 0.16459566079435778, volume: 0.0922418266735859, height: 0.6266666666666665}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [2, 5]
- [4, 5]
