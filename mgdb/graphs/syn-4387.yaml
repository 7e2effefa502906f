id: syn-4387
topology: ARM*2+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:1230
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 1230
nodes:
- {id: 0, label: ARM_A, length: 0.1702957462901752, volume: 0.10166139240506329, height: 0.7643467643467643}
- {id: 1, label: HEAD, length: 0.0859418436380502, volume: 0.11352848101265824, height: 0.7902319902319902}
- {id: 2, label: BODY_LEGS, length: 0.14347978139575635, volume: 0.3785601265822785,
  height: 0.544660467737391}
- {id: 3, label: ARM_B, length: 0.17460639472722733, volume: 0.08913502109704642,
  height: 0.8550497121925694}
- {id: 4, label: LEG_A, length: 0.20517256775555962, volume: 0.16402953586497893,
  height: 0.20358588779641407}
- {id: 5, label: LEG_B, length: 0.22050366619323125, volume: 0.1530854430379747, height: 0.18895738407933524}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
