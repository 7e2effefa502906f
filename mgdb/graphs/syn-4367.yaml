id: syn-4367
topology: ARM*2+BODY+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 13_26:630
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 13_26.bvh
  frame: 630
nodes:
- {id: 0, label: LEG_A, length: 0.1881251144826241, volume: 0.12175137626424273, height: 0.1867088607594936}
- {id: 1, label: BODY_LEGS, length: 0.1537283178278801, volume: 0.4423249263858661,
  height: 0.5949367088607594}
- {id: 2, label: LEG_B, length: 0.19607341150614954, volume: 0.12648828575086418,
  height: 0.1920433996383363}
- {id: 3, label: HEAD, length: 0.07816114323384478, volume: 0.10702854948150045, height: 0.9113924050632909}
- {id: 4, label: ARM_A, length: 0.17330987403275686, volume: 0.0756625272052234, height: 0.9012658227848102}
- {id: 5, label: BODY, length: 0.027737990676042126, volume: 0.03149404685699654,
  height: 0.810126582278481}
- {id: 6, label: ARM_B, length: 0.18286414824070257, volume: 0.09525028805530662,
  height: 0.8755274261603374}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [1, 6]
- [3, 4]
- [3, 5]
- [4, 5]
- [5, 6]
