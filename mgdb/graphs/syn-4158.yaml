id: syn-4158
topology: ARM*2+BODY+BODY_UPARM+HEAD_UPARMS_BODY+LEG*2/c2
provenance:
  kind: synthetic
  unit: bvh
  name: 05_04:780
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 05_04.bvh
  frame: 780
nodes:
- {id: 0, label: LEG_A, length: 0.10544506807078653, volume: 0.05152404030098202,
  height: 0.5857843137254902}
- {id: 1, label: ARM_A, length: 0.08426623444664341, volume: 0.07397015686774647,
  height: 0.7775263951734541}
- {id: 2, label: BODY, length: 0.06981229123652302, volume: 0.07843387323045531, height: 0.6316844919786098}
- {id: 3, label: LEG_B, length: 0.19617876162275769, volume: 0.12460145389618672,
  height: 0.2544563279857398}
- {id: 4, label: LEG_A, length: 0.028869127189764244, volume: 0.02525188113761, height: 0.5161764705882353}
- {id: 5, label: BODY_UPARM, length: 0.06330739056540673, volume: 0.13046805254431834,
  height: 0.7274509803921568}
- {id: 6, label: HEAD_UPARMS_BODY, length: 0.0825046638778037, volume: 0.1740849381456447,
  height: 0.9037114845938375}
- {id: 7, label: LEG_B, length: 0.22658926529323425, volume: 0.19474556816732563,
  height: 0.25233142037302725}
- {id: 8, label: LOWBODY, length: 0.04056217885189658, volume: 0.06593546741487055,
  height: 0.6025910364145658}
- {id: 9, label: ARM_B, length: 0.10246501884518378, volume: 0.08098456829486037,
  height: 0.6101651186790504}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [1, 6]
- [2, 4]
- [2, 7]
- [2, 8]
- [3, 4]
- [4, 7]
- [4, 8]
- [5, 6]
- [5, 8]
- [5, 9]
- [7, 8]
- [8, 9]
