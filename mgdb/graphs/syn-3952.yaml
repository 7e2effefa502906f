id: syn-3952
topology: ARM+BODY_LEGS+HEAD_UPARM/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 01_03:3330
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_03.bvh
  frame: 3330
nodes:
- {id: 0, label: BODY_LEGS, length: 0.38138589332356027, volume: 0.15344506517690873,
  height: 0.12980589772303097}
- {id: 1, label: BODY_LEGS, length: 0.3118399589459849, volume: 0.5957790192427065,
  height: 0.5524176294394522}
- {id: 2, label: ARM_A, length: 0.18260490003233504, volume: 0.08019863438857852,
  height: 0.6836384439359269}
- {id: 3, label: HEAD_UPARM, length: 0.12416924769811971, volume: 0.17057728119180632,
  height: 0.9078947368421053}
edges:
- [0, 1]
- [1, 2]
- [1, 3]
- [2, 3]
