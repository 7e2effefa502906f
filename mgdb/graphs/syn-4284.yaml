id: syn-4284
topology: ARM*2+BODY_LEGS+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: bvh
  name: 06_02:660
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  bvh: 06_02.bvh
  frame: 660
nodes:
- {id: 0, label: LEG_B, length: 0.03091734130536204, volume: 0.012506380806533947,
  height: 0.034188034188034185}
- {id: 1, label: LEG_A, length: 0.1684893278117179, volume: 0.12263910158244003, height: 0.24358974358974356}
- {id: 2, label: LEG_A, length: 0.23974701306625282, volume: 0.1339969372128637, height: 0.18097793679189025}
- {id: 3, label: ARM_B, length: 0.13514228613538834, volume: 0.07554874936191935,
  height: 0.6535674470457079}
- {id: 4, label: HEAD_UPARM, length: 0.09228264973155079, volume: 0.16092394078611538,
  height: 0.8970588235294116}
- {id: 5, label: BODY_LEGS, length: 0.1571835859482517, volume: 0.37353241449719243,
  height: 0.6092032967032966}
- {id: 6, label: ARM_A, length: 0.17623779600147632, volume: 0.12085247575293517,
  height: 0.7323717948717949}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 5]
- [2, 5]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 6]
