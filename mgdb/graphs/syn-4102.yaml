id: syn-4102
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 05_02:390
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_02.bvh
  frame: 390
nodes:
- {id: 0, label: ARM_B, length: 0.15403237856141241, volume: 0.10269576379974325,
  height: 0.8229059829059828}
- {id: 1, label: LEG_B, length: 0.1677280919417224, volume: 0.09576379974326059, height: 0.13277335691128797}
- {id: 2, label: LOWBODY, length: 0.08859141086047041, volume: 0.18883183568677792,
  height: 0.673611111111111}
- {id: 3, label: BODY_LEGS, length: 0.12471497013901549, volume: 0.26829268292682923,
  height: 0.4483109483109483}
- {id: 4, label: LEG_A, length: 0.1827991979330466, volume: 0.08356867779204107, height: 0.15780310224754665}
- {id: 5, label: BODY, length: 0.020252700350039562, volume: 0.019897304236200255,
  height: 0.7962962962962962}
- {id: 6, label: HEAD, length: 0.08706068083664814, volume: 0.11129653401797175, height: 0.90997150997151}
- {id: 7, label: ARM_A, length: 0.17482056937764498, volume: 0.12965340179717588,
  height: 0.6855290303566165}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 7]
- [3, 4]
- [3, 7]
- [5, 6]
- [5, 7]
- [6, 7]
