id: syn-4517
topology: ARM+BODY_LEGS+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: bvh
  name: 01_08:1275
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 01_08.bvh
  frame: 1275
nodes:
- {id: 0, label: LEG_B, length: 0.24538016816025865, volume: 0.1685457516339869, height: 0.2787698412698413}
- {id: 1, label: LEG_A, length: 0.26146477792002465, volume: 0.19370915032679736,
  height: 0.23424723424723426}
- {id: 2, label: BODY_LEGS, length: 0.21941290436895142, volume: 0.4830882352941176,
  height: 0.5878894767783657}
- {id: 3, label: ARM_A, length: 0.21808651090502318, volume: 0.06446078431372548,
  height: 0.8524397413286301}
- {id: 4, label: HEAD, length: 0.05565563864574211, volume: 0.09019607843137255, height: 0.8194444444444444}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 3]
- [2, 4]
- [3, 4]
